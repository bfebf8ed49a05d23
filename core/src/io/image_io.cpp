#include "retarget2d/io/image_io.h"

#include "retarget2d/error.h"
#include "retarget2d/io/atomic_file.h"

#include <opencv2/imgcodecs.hpp>

namespace retarget2d {

void write_image(const cv::Mat& image, const std::string& path) {
  write_atomically(path, [&](const std::string& tmp) {
    bool ok = false;
    try {
      ok = cv::imwrite(tmp, image);
    } catch (const cv::Exception& e) {
      throw InputError(path + ": cannot be written as an image (" + e.err + ")");
    }
    if (!ok) throw InputError(path + ": cannot be written as an image");
  });
}

} // namespace retarget2d
