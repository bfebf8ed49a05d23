#pragma once
// The viewer's OpenGL drawing: characters registered once (faces, rest positions, picture), their positions
// uploaded per frame; lines in screen pixels. Needs a current OpenGL 3.3 core context.
#include "gl.h"
#include "scene.h"

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace retarget2d::viewer {

class Renderer {
public:
  // Compiles mesh.vert/.frag and lines.vert/.frag from `shader_dir`; throws std::runtime_error with the
  // compiler's log.
  explicit Renderer(const std::string& shader_dir);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Registers a character and returns its handle; its buffers are made here, once.
  //   rest     #V by 2 rest positions (its picture's pixels)
  //   F        #F by 3 triangles
  //   order    the faces in drawing order (back to front); empty: F's order
  //   picture  BGRA, its rest positions' pixel frame
  int add_mesh(const Eigen::MatrixX2d& rest, const Eigen::MatrixX3i& F, const std::vector<int>& order,
               const cv::Mat& picture);
  // Another picture for mesh `mesh` (BGRA, the same pixel frame as its first); returns its index (the first
  // is 0). show_picture picks the one it is drawn with.
  int add_picture(int mesh, const cv::Mat& picture);
  void show_picture(int mesh, int picture);
  // Per frame: V  #V by 2 positions, uploaded into the existing buffer.
  void set_positions(int mesh, const Eigen::MatrixX2d& V);
  // Where mesh `mesh` goes on the screen (clipped to the placement's box); drawn only when visible.
  void place(int mesh, const Placement& at, bool visible = true);
  // Line segments, two vertices each, replacing the last set.
  void set_lines(const std::vector<LineVertex>& lines);

  // Clears to white and draws every mesh (with its wireframe when asked), then the lines, into a framebuffer
  // of `width` by `height` pixels showing `screen` (the window's size, in the units of place() and the lines).
  void draw(int width, int height, glm::vec2 screen, bool wireframe) const;

private:
  struct MeshBuffers {
    GLuint vao = 0, positions = 0, rest = 0, indices = 0;
    std::vector<GLuint> textures;
    int shown = 0; // the texture drawn
    GLsizei count = 0, vertices = 0;
    glm::vec2 size{1, 1};
    Placement at;
    bool visible = true;
  };
  std::vector<MeshBuffers> meshes_;
  GLuint mesh_program_ = 0, line_program_ = 0, line_vao_ = 0, line_buffer_ = 0;
  struct MeshUniforms {
    GLint screen = -1, picture = -1, colour = -1, scale = -1, offset = -1, size = -1, wire = -1;
  } mesh_uniforms_; // looked up once, after linking
  GLint line_screen_ = -1;
  GLsizei line_count_ = 0, line_capacity_ = 0;
};

} // namespace retarget2d::viewer
