#pragma once
#include "retarget2d/image/read_image.h"

namespace retarget2d {

struct MaskOptions {
  // Holes with an area under this fraction of the foreground area are filled: eyes, highlights and
  // specks drawn in the background colour. Larger holes (a gap enclosed by a tail or crossed legs) stay.
  double fill_hole_fraction = 0.0025;
};

struct ForegroundMask {
  // Alpha: the drawing's alpha channel; Colour: the pixels that differ from the background; Strokes: the
  // region a drawing's strokes enclose (a line drawing on paper).
  enum class Source { Alpha, Colour, Strokes };
  cv::Mat mask; // height by width CV_8U, 255 on the character: its largest component, small holes filled
  // The mask with the alpha channel's partial coverage along its outline (the pixels within one of the
  // outline, on either side), where the source is Alpha: an antialiased edge places the outline to a
  // fraction of a pixel (the skeleton's input). Otherwise the mask itself.
  cv::Mat coverage;
  Source source = Source::Alpha;
  int holes_filled = 0; // holes under MaskOptions::fill_hole_fraction that were filled
  int holes_kept = 0;   // holes kept as real holes of the character
  bool touches_border = false;
  double area = 0; // foreground pixels (each pixel has area 1)
};

// The character's silhouette. The alpha channel decides where it is meaningful (some pixels transparent);
// otherwise the background colour is the median of the image border and a pixel is foreground when its
// colour differs from it by more than Otsu's threshold on that difference, so white-on-black and
// black-on-white silhouettes both work; where those pixels are strokes that enclose far more than they
// cover (a line drawing), the character is what they enclose. Throws InputError (without a file name) when there is no
// foreground or nothing but foreground.
ForegroundMask foreground_mask(const Image& image, const MaskOptions& options = {});

// The largest 8-connected component of `mask` (CV_8U, nonzero inside) as a 0/255 mask: the character,
// without specks and stray marks.
cv::Mat largest_component(const cv::Mat& mask);

} // namespace retarget2d
