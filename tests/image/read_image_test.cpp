#include "retarget2d/error.h"
#include "retarget2d/image/read_image.h"
#include "support/test_support.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <fstream>

using namespace retarget2d;

namespace {

cv::Mat disc(int size) {
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::circle(img, {size / 2, size / 2}, size / 3, cv::Scalar(20, 40, 200), cv::FILLED);
  return img;
}

} // namespace

TEST(ReadImage, ReadsEveryFormatOpenCvWrites) {
  test::TempDir tmp;
  const cv::Mat img = disc(64);
  for (const std::string ext : {"png", "jpg", "bmp", "tiff"}) {
    const std::string path = tmp.file("disc." + ext);
    ASSERT_TRUE(cv::imwrite(path, img));
    const Image read = read_image(path);
    EXPECT_EQ(read.bgra.type(), CV_8UC4) << ext;
    EXPECT_EQ(read.bgra.size(), img.size()) << ext;
    EXPECT_FALSE(read.has_alpha) << ext;
    const cv::Vec4b centre = read.bgra.at<cv::Vec4b>(32, 32);
    EXPECT_NEAR(centre[2], 200, 8) << ext; // red channel of the disc
  }
}

TEST(ReadImage, KeepsAlpha) {
  test::TempDir tmp;
  cv::Mat rgba(40, 50, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  cv::rectangle(rgba, cv::Rect(10, 10, 20, 15), cv::Scalar(10, 200, 30, 255), cv::FILLED);
  ASSERT_TRUE(cv::imwrite(tmp.file("a.png"), rgba));
  const Image read = read_image(tmp.file("a.png"));
  EXPECT_TRUE(read.has_alpha);
  EXPECT_EQ(read.bgra.at<cv::Vec4b>(0, 0)[3], 0);
  EXPECT_EQ(read.bgra.at<cv::Vec4b>(15, 15)[3], 255);
}

TEST(ReadImage, ScalesSixteenBitImages) {
  test::TempDir tmp;
  cv::Mat img(20, 20, CV_16UC1, cv::Scalar(65535));
  img(cv::Rect(5, 5, 10, 10)).setTo(0);
  img(cv::Rect(0, 0, 3, 3)).setTo(32768); // mid grey stays mid grey: scaled, not gamma-encoded
  ASSERT_TRUE(cv::imwrite(tmp.file("g16.png"), img));
  const Image read = read_image(tmp.file("g16.png"));
  EXPECT_EQ(read.bgra.at<cv::Vec4b>(19, 19)[0], 255);
  EXPECT_EQ(read.bgra.at<cv::Vec4b>(10, 10)[0], 0);
  EXPECT_NEAR(read.bgra.at<cv::Vec4b>(1, 1)[0], 128, 1);
  cv::Mat colour(20, 20, CV_16UC4, cv::Scalar(65535, 32768, 0, 65535));
  ASSERT_TRUE(cv::imwrite(tmp.file("c16.png"), colour));
  const cv::Vec4b c = read_image(tmp.file("c16.png")).bgra.at<cv::Vec4b>(3, 3);
  EXPECT_EQ(c, cv::Vec4b(255, 128, 0, 255));
}

TEST(ReadImage, ReadsGifFirstFrameAndTransparency) {
  test::TempDir tmp;
  cv::Mat gray(30, 40, CV_8U, cv::Scalar(0));
  cv::rectangle(gray, cv::Rect(5, 6, 20, 10), 255, cv::FILLED);
  test::write_gif(tmp.file("plain.gif"), gray);
  Image read = read_image(tmp.file("plain.gif"));
  ASSERT_EQ(read.bgra.size(), gray.size());
  EXPECT_FALSE(read.has_alpha);
  EXPECT_EQ(read.bgra.at<cv::Vec4b>(10, 10), cv::Vec4b(255, 255, 255, 255));
  EXPECT_EQ(read.bgra.at<cv::Vec4b>(0, 0), cv::Vec4b(0, 0, 0, 255));

  test::write_gif(tmp.file("transparent.gif"), gray, 0);
  read = read_image(tmp.file("transparent.gif"));
  EXPECT_TRUE(read.has_alpha);
  EXPECT_EQ(read.bgra.at<cv::Vec4b>(0, 0)[3], 0);
  EXPECT_EQ(read.bgra.at<cv::Vec4b>(10, 10)[3], 255);
}

TEST(ReadImage, ReadsRealMpeg7Gif) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  const Image read = read_image(data + "/silhouettes/mpeg7/horse-1.gif");
  EXPECT_GT(read.bgra.cols, 100);
  EXPECT_GT(read.bgra.rows, 100);
  cv::Mat gray;
  cv::cvtColor(read.bgra, gray, cv::COLOR_BGRA2GRAY);
  const int white = cv::countNonZero(gray > 127);
  EXPECT_GT(white, 0.05 * gray.total()); // a white horse on black
  EXPECT_LT(white, 0.7 * gray.total());
}

TEST(ReadImage, RefusesMissingDamagedAndEmptyFilesNamingThem) {
  test::TempDir tmp;
  auto message = [](const std::string& path) {
    try {
      read_image(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(tmp.file("none.png")), tmp.file("none.png") + ": no such file");
  std::ofstream(tmp.file("junk.png")) << "this is not a png";
  EXPECT_NE(message(tmp.file("junk.png")).find("junk.png: not a readable image"), std::string::npos);
  std::ofstream(tmp.file("bad.gif")) << "GIF89a and then nothing";
  EXPECT_NE(message(tmp.file("bad.gif")).find("bad.gif: "), std::string::npos);
  std::ofstream(tmp.file("empty.jpg")).close();
  EXPECT_NE(message(tmp.file("empty.jpg")).find("empty.jpg: "), std::string::npos);
  EXPECT_NE(message(tmp.path()).find("is a directory"), std::string::npos);
}

TEST(ReadImage, RefusesImagesOverTheSizeLimit) {
  test::TempDir tmp;
  // A GIF header claims its size before any pixel is decoded: the limit is checked before memory is spent.
  cv::Mat gray(2, kMaxImageSide + 1, CV_8U, cv::Scalar(0));
  test::write_gif(tmp.file("wide.gif"), gray);
  try {
    read_image(tmp.file("wide.gif"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("over the limit"), std::string::npos) << e.what();
  }
}

// PNG is read by libpng directly (its warnings kept off stderr): the same pixels as OpenCV reads, on every
// real drawing of the shared data, one of which carries an sRGB profile libpng warns about.
TEST(ReadImage, ReadsRealPngsAsOpenCvDoes) {
  RETARGET2D_SHARED_DATA_OR_SKIP(data);
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(data)) {
    if (e.path().extension() != ".png") continue;
    cv::Mat theirs = cv::imread(e.path().string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(theirs.empty()) << e.path();
    if (theirs.depth() != CV_8U) continue; // OpenCV keeps 16 bits, the test above scales them
    const Image ours = read_image(e.path().string());
    EXPECT_EQ(ours.has_alpha, theirs.channels() == 4) << e.path();
    if (theirs.channels() != 4)
      cv::cvtColor(theirs, theirs, theirs.channels() == 1 ? cv::COLOR_GRAY2BGRA : cv::COLOR_BGR2BGRA);
    ASSERT_EQ(ours.bgra.size(), theirs.size()) << e.path();
    EXPECT_LE(cv::norm(ours.bgra, theirs, cv::NORM_INF), 1) << e.path();
    ++n;
  }
  EXPECT_GT(n, 5);
}
