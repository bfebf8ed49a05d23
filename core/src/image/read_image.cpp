#include "retarget2d/image/read_image.h"

#include "retarget2d/error.h"

#include <gif_lib.h>
#include <png.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <memory>

namespace retarget2d {
namespace {

void check_size(const std::string& path, long long width, long long height) {
  if (width <= 0 || height <= 0) throw InputError(path + ": the image is empty (0 pixels)");
  if (width > kMaxImageSide || height > kMaxImageSide || width * height > kMaxImagePixels)
    throw InputError(path + ": the image is " + std::to_string(width) + "x" + std::to_string(height) +
                     ", over the limit of " + std::to_string(kMaxImageSide) + " pixels a side and " +
                     std::to_string(kMaxImagePixels / 1'000'000) + " megapixels");
}

// The file's first bytes, fewer if it is shorter.
std::string head(const std::string& path, size_t n) {
  std::string out(n, '\0');
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return {};
  out.resize(std::fread(out.data(), 1, n, f));
  std::fclose(f);
  return out;
}

// PNG through libpng's simplified API, which keeps libpng's warnings (an sRGB profile libpng thinks wrong,
// common in drawings exported from paint programs) in png.message rather than printing them on stderr, as
// OpenCV's reader lets libpng do. Any bit depth, palette or grey, to 8-bit BGRA with straight alpha.
Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw InputError(path + ": not a readable image (PNG: " + png.message + ")");
  Image image;
  try {
    check_size(path, png.width, png.height);
    image.has_alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
    png.format = PNG_FORMAT_BGRA;
    png.flags |= PNG_IMAGE_FLAG_16BIT_sRGB; // 16-bit channels scaled to 8 as they are, as OpenCV's reader does
    image.bgra = cv::Mat(static_cast<int>(png.height), static_cast<int>(png.width), CV_8UC4);
  } catch (...) {
    png_image_free(&png);
    throw;
  }
  // finish_read frees what begin_read took, whether it succeeds or not.
  if (!png_image_finish_read(&png, nullptr, image.bgra.data, static_cast<png_int_32>(image.bgra.step), nullptr))
    throw InputError(path + ": PNG data is damaged (" + png.message + ")");
  return image;
}

// The first frame of a GIF composited onto its logical screen; pixels outside the frame and the
// transparent colour index become transparent.
Image read_gif(const std::string& path) {
  int error = 0;
  std::unique_ptr<GifFileType, void (*)(GifFileType*)> gif(DGifOpenFileName(path.c_str(), &error), [](GifFileType* g) {
    int e = 0;
    DGifCloseFile(g, &e);
  });
  if (!gif) throw InputError(path + ": not a readable GIF (" + GifErrorString(error) + ")");
  check_size(path, gif->SWidth, gif->SHeight);
  if (DGifSlurp(gif.get()) != GIF_OK || gif->ImageCount < 1)
    throw InputError(path + ": GIF data is damaged (" + GifErrorString(gif->Error) + ")");

  const SavedImage& frame = gif->SavedImages[0];
  const ColorMapObject* colours = frame.ImageDesc.ColorMap ? frame.ImageDesc.ColorMap : gif->SColorMap;
  if (!colours) throw InputError(path + ": GIF has no colour map");
  GraphicsControlBlock gcb;
  int transparent = NO_TRANSPARENT_COLOR;
  if (DGifSavedExtensionToGCB(gif.get(), 0, &gcb) == GIF_OK) transparent = gcb.TransparentColor;

  Image image;
  image.has_alpha = transparent != NO_TRANSPARENT_COLOR;
  image.bgra = cv::Mat(gif->SHeight, gif->SWidth, CV_8UC4, cv::Scalar(0, 0, 0, image.has_alpha ? 0 : 255));
  const GifImageDesc& d = frame.ImageDesc;
  for (int y = 0; y < d.Height; ++y) {
    const int row = d.Top + y;
    if (row < 0 || row >= gif->SHeight) continue;
    for (int x = 0; x < d.Width; ++x) {
      const int col = d.Left + x;
      if (col < 0 || col >= gif->SWidth) continue;
      const int index = frame.RasterBits[static_cast<size_t>(y) * d.Width + x];
      if (index == transparent || index >= colours->ColorCount) continue;
      const GifColorType& c = colours->Colors[index];
      image.bgra.at<cv::Vec4b>(row, col) = cv::Vec4b(c.Blue, c.Green, c.Red, 255);
    }
  }
  return image;
}

} // namespace

Image read_image(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, not an image");
  const std::string magic = head(path, 8);
  if (magic.rfind("GIF", 0) == 0) return read_gif(path);
  if (magic == "\x89PNG\r\n\x1a\n") return read_png(path);

  cv::Mat raw;
  try {
    raw = cv::imread(path, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception& e) {
    throw InputError(path + ": cannot be decoded as an image (" + e.err + ")");
  }
  if (raw.empty()) throw InputError(path + ": not a readable image (PNG, JPEG, BMP, TIFF or GIF)");
  check_size(path, raw.cols, raw.rows);

  if (raw.depth() != CV_8U) {
    const double scale = raw.depth() == CV_16U                            ? 1.0 / 257.0
                         : raw.depth() == CV_32F || raw.depth() == CV_64F ? 255.0
                                                                          : 1.0;
    raw.convertTo(raw, CV_8U, scale);
  }
  Image image;
  image.has_alpha = raw.channels() == 4;
  switch (raw.channels()) {
  case 1:
    cv::cvtColor(raw, image.bgra, cv::COLOR_GRAY2BGRA);
    break;
  case 3:
    cv::cvtColor(raw, image.bgra, cv::COLOR_BGR2BGRA);
    break;
  case 4:
    image.bgra = raw;
    break;
  default:
    throw InputError(path + ": unsupported image with " + std::to_string(raw.channels()) + " channels");
  }
  return image;
}

} // namespace retarget2d
