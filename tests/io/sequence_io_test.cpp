#include "retarget2d/error.h"
#include "retarget2d/io/sequence_io.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace retarget2d;

namespace {

Mesh square() {
  Eigen::MatrixX2d V(4, 2);
  V << 0, 0, 10, 0, 10, 10, 0, 10;
  Eigen::MatrixX3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  Mesh m = mesh_from_matrices(V, F);
  set_image_texcoords(m, 10, 10);
  return m;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

void expect_input_error(const std::string& dir, const std::string& says) {
  try {
    read_sequence(dir);
    ADD_FAILURE() << "no error for " << dir;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

} // namespace

TEST(SequenceIO, WritesAndReadsBackEveryFrameInOrder) {
  test::TempDir tmp;
  std::vector<Eigen::MatrixX2d> frames;
  for (int k = 0; k < 12; ++k) {
    Eigen::MatrixX2d V(4, 2);
    V << 0, 0, 10, 0, 10, 10 + k, 0, 10;
    frames.push_back(V);
  }
  write_sequence(tmp.path(), square(), frames);
  const Sequence s = read_sequence(tmp.path());
  ASSERT_EQ(s.frames.size(), 12u);
  EXPECT_EQ(s.frame_files[1], "frame_0002.obj");
  EXPECT_EQ(s.frame_files[11], "frame_0012.obj");
  for (int k = 0; k < 12; ++k) EXPECT_NEAR(s.frames[k](2, 1), 10 + k, 1e-9);
  EXPECT_TRUE(s.base.has_vertex_texcoords2D());
}

TEST(SequenceIO, NaturalOrderAndFirstFrameAsBase) {
  EXPECT_TRUE(natural_less("frame_2.obj", "frame_10.obj"));
  EXPECT_FALSE(natural_less("frame_10.obj", "frame_2.obj"));
  EXPECT_TRUE(natural_less("a.obj", "b.obj"));
  test::TempDir tmp;
  const std::string faces = "f 1 2 3\nf 1 3 4\n";
  write_file(tmp.file("frame_10.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n" + faces);
  write_file(tmp.file("frame_2.obj"), "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\n" + faces);
  const Sequence s = read_sequence(tmp.path());
  ASSERT_EQ(s.frame_files.size(), 2u);
  EXPECT_EQ(s.frame_files[0], "frame_2.obj");
  EXPECT_NEAR(s.base.point(s.base.vertex_handle(1))[0], 2, 1e-6); // no base.obj: the first frame
}

TEST(SequenceIO, BadSequencesNameTheFirstOffendingFile) {
  test::TempDir tmp;
  expect_input_error(tmp.file("missing"), "not a folder");
  expect_input_error(tmp.path(), "no frame");
  const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";
  write_file(tmp.file("base.obj"), quad + "f 1 2 3\nf 1 3 4\n");
  write_file(tmp.file("frame_1.obj"), quad + "f 1 2 3\nf 1 3 4\n");
  write_file(tmp.file("frame_2.obj"), quad + "v 2 2 0\nf 1 2 3\nf 1 3 4\n");
  expect_input_error(tmp.path(), "frame_2.obj: 5 vertices");
  write_file(tmp.file("frame_2.obj"), quad + "f 1 2 4\nf 2 3 4\n");
  expect_input_error(tmp.path(), "frame_2.obj: its face list differs");
  write_file(tmp.file("frame_2.obj"), "v 0 0 0\nv nan 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n");
  expect_input_error(tmp.path(), "frame_2.obj");
  std::filesystem::remove(tmp.file("frame_2.obj"));
  expect_input_error(tmp.path(), "a single frame");
  write_file(tmp.file("frame_2.obj"), quad + "f 1 2 3\nf 1 3 4\n");
  write_file(tmp.file("base.obj"), quad + "v 2 2 0\nf 1 2 3\nf 1 3 4\nf 1 3 5\n");
  write_file(tmp.file("frame_1.obj"), quad + "v 2 2 0\nf 1 2 3\nf 1 3 4\nf 1 3 5\n");
  write_file(tmp.file("frame_2.obj"), quad + "v 2 2 0\nf 1 2 3\nf 1 3 4\nf 1 3 5\n");
  expect_input_error(tmp.path(), "base.obj: triangle 3 has zero area");
}
