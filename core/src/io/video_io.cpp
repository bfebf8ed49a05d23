#include "retarget2d/io/video_io.h"

#include "retarget2d/error.h"
#include "retarget2d/io/atomic_file.h"

#include <gif_lib.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>

namespace retarget2d {

cv::Mat over_background(const cv::Mat& bgra, const cv::Scalar& background) {
  cv::Mat out(bgra.size(), CV_8UC3);
  for (int y = 0; y < bgra.rows; ++y) {
    const auto* s = bgra.ptr<cv::Vec4b>(y);
    auto* d = out.ptr<cv::Vec3b>(y);
    for (int x = 0; x < bgra.cols; ++x) {
      const int a = s[x][3];
      for (int k = 0; k < 3; ++k)
        d[x][k] = static_cast<uchar>((s[x][k] * a + static_cast<int>(background[k]) * (255 - a) + 127) / 255);
    }
  }
  return out;
}

namespace {

void check_frames(const std::vector<cv::Mat>& frames, const std::string& path) {
  if (frames.empty()) throw InputError(path + ": no frame to write");
  for (const cv::Mat& f : frames)
    if (f.type() != CV_8UC4 || f.size() != frames[0].size())
      throw std::invalid_argument(path + ": the frames must be BGRA and all of one size");
}

} // namespace

void write_mp4(const std::vector<cv::Mat>& frames, const std::string& path, double fps) {
  check_frames(frames, path);
  write_atomically(path, [&](const std::string& tmp) {
    cv::VideoWriter writer(tmp, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, frames[0].size());
    if (!writer.isOpened()) throw InputError(path + ": the video writer cannot encode MPEG-4 here");
    for (const cv::Mat& f : frames) writer.write(over_background(f));
    writer.release();
  });
}

void write_gif(const std::vector<cv::Mat>& frames, const std::string& path, double fps) {
  check_frames(frames, path);
  write_atomically(path, [&](const std::string& tmp) {
    int error = 0;
    // Closed on every way out (the buffers below may throw bad_alloc).
    const auto close = [](GifFileType* g) {
      int e = 0;
      EGifCloseFile(g, &e);
    };
    std::unique_ptr<GifFileType, decltype(close)> owner(EGifOpenFileName(tmp.c_str(), false, &error), close);
    GifFileType* gif = owner.get();
    if (!gif) throw InputError(path + ": cannot be written (" + GifErrorString(error) + ")");
    const auto fail = [&](const char* what) { throw std::runtime_error(path + ": " + what); };
    const int w = frames[0].cols, h = frames[0].rows;
    // One palette for the whole animation, so colours do not shimmer from frame to frame: 255 colours
    // quantised from a sample of every frame's opaque pixels (index 255 is transparency), each pixel then
    // mapped through a table of the nearest entry for 32 levels a channel.
    std::vector<GifByteType> sr, sg, sb;
    const size_t pixels = frames.size() * static_cast<size_t>(w) * static_cast<size_t>(h);
    const size_t stride = std::max<size_t>(1, pixels / 262144);
    size_t counter = 0;
    for (const cv::Mat& f : frames)
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          if (const cv::Vec4b p = f.at<cv::Vec4b>(y, x); p[3] >= 128 && counter++ % stride == 0)
            sb.push_back(p[0]), sg.push_back(p[1]), sr.push_back(p[2]);
    if (sr.empty()) sr = sg = sb = {0};
    int colours = 255;
    GifColorType palette[256] = {};
    std::vector<GifByteType> sample_index(sr.size());
    if (GifQuantizeBuffer(static_cast<unsigned>(sr.size()), 1, &colours, sr.data(), sg.data(), sb.data(),
                          sample_index.data(), palette) == GIF_ERROR)
      fail("colour quantisation");
    std::vector<GifByteType> nearest(32 * 32 * 32);
    for (int c = 0; c < 32 * 32 * 32; ++c) {
      const int r = (c >> 10) * 8 + 4, g = ((c >> 5) & 31) * 8 + 4, b = (c & 31) * 8 + 4;
      int best = 0, best_d = std::numeric_limits<int>::max();
      for (int k = 0; k < std::min(colours, 255); ++k) {
        const int dr = r - palette[k].Red, dg = g - palette[k].Green, db = b - palette[k].Blue;
        if (const int d = dr * dr + dg * dg + db * db; d < best_d) best_d = d, best = k;
      }
      nearest[static_cast<size_t>(c)] = static_cast<GifByteType>(best);
    }
    ColorMapObject* map = GifMakeMapObject(256, palette);
    EGifSetGifVersion(gif, true);
    const bool screen = EGifPutScreenDesc(gif, w, h, 8, 0, map) != GIF_ERROR;
    GifFreeMapObject(map);
    if (!screen) fail("screen descriptor");
    // Loop forever (the Netscape application extension).
    unsigned char loop[3] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0") == GIF_ERROR ||
        EGifPutExtensionBlock(gif, 3, loop) == GIF_ERROR || EGifPutExtensionTrailer(gif) == GIF_ERROR)
      fail("loop extension");
    std::vector<GifByteType> index(static_cast<size_t>(w));
    for (const cv::Mat& f : frames) {
      GraphicsControlBlock gcb{};
      gcb.DisposalMode = DISPOSE_BACKGROUND;
      gcb.DelayTime = std::max(1, static_cast<int>(std::lround(100.0 / fps)));
      gcb.TransparentColor = 255;
      GifByteType ext[4];
      const size_t n = EGifGCBToExtension(&gcb, ext);
      if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(n), ext) == GIF_ERROR ||
          EGifPutImageDesc(gif, 0, 0, w, h, false, nullptr) == GIF_ERROR)
        fail("frame header");
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          const cv::Vec4b p = f.at<cv::Vec4b>(y, x);
          index[static_cast<size_t>(x)] =
              p[3] < 128 ? 255 : nearest[static_cast<size_t>((p[2] >> 3) << 10 | (p[1] >> 3) << 5 | p[0] >> 3)];
        }
        if (EGifPutLine(gif, index.data(), w) == GIF_ERROR) fail("pixels");
      }
    }
    if (EGifCloseFile(owner.release(), &error) == GIF_ERROR)
      throw std::runtime_error(path + ": " + GifErrorString(error));
    // giflib creates its file readable by its owner only; the other exports are not.
    std::filesystem::permissions(tmp, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                                          std::filesystem::perms::group_read | std::filesystem::perms::others_read);
  });
}

} // namespace retarget2d
