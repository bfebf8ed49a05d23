#include "renderer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace retarget2d::viewer {
namespace {

// Throws with the compiler's or the linker's log when `status` of shader or program `id` is not set.
void check(GLuint id, GLenum status, void (*get)(GLuint, GLenum, GLint*),
           void (*log)(GLuint, GLsizei, GLsizei*, GLchar*), const std::string& what) {
  GLint ok = 0;
  get(id, status, &ok);
  if (ok) return;
  char text[2048];
  log(id, sizeof text, nullptr, text);
  throw std::runtime_error(what + ": " + text);
}

GLuint compile(GLenum kind, const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the shader");
  std::stringstream text;
  text << in.rdbuf();
  const std::string source = text.str();
  const char* s = source.c_str();
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &s, nullptr);
  glCompileShader(shader);
  try {
    check(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, path);
  } catch (...) {
    glDeleteShader(shader);
    throw;
  }
  return shader;
}

GLuint program(const std::string& dir, const std::string& name) {
  const GLuint vs = compile(GL_VERTEX_SHADER, dir + "/" + name + ".vert");
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, dir + "/" + name + ".frag");
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);
  glDeleteShader(fs);
  try {
    check(p, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, dir + "/" + name);
  } catch (...) {
    glDeleteProgram(p);
    throw;
  }
  return p;
}

std::vector<float> floats(const Eigen::MatrixX2d& V) {
  std::vector<float> out(static_cast<size_t>(2 * V.rows()));
  Eigen::Map<Eigen::Matrix<float, Eigen::Dynamic, 2, Eigen::RowMajor>>(out.data(), V.rows(), 2) = V.cast<float>();
  return out;
}

} // namespace

Renderer::Renderer(const std::string& shader_dir) : mesh_program_(program(shader_dir, "mesh")) {
  try {
    line_program_ = program(shader_dir, "lines");
  } catch (...) { // the destructor does not run for a constructor that throws
    glDeleteProgram(mesh_program_);
    throw;
  }
  const auto at = [this](const char* name) { return glGetUniformLocation(mesh_program_, name); };
  mesh_uniforms_ = {at("u_screen"), at("u_picture"), at("u_colour"), at("u_scale"),
                    at("u_offset"), at("u_size"),    at("u_wire")};
  line_screen_ = glGetUniformLocation(line_program_, "u_screen");
  glGenVertexArrays(1, &line_vao_);
  glGenBuffers(1, &line_buffer_);
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_buffer_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(LineVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex),
                        reinterpret_cast<const void*>(offsetof(LineVertex, colour)));
  glBindVertexArray(0);
}

Renderer::~Renderer() {
  for (const auto& m : meshes_) {
    glDeleteVertexArrays(1, &m.vao);
    const GLuint buffers[] = {m.positions, m.rest, m.indices};
    glDeleteBuffers(3, buffers);
    glDeleteTextures(static_cast<GLsizei>(m.textures.size()), m.textures.data());
  }
  glDeleteVertexArrays(1, &line_vao_);
  glDeleteBuffers(1, &line_buffer_);
  glDeleteProgram(mesh_program_);
  glDeleteProgram(line_program_);
}

int Renderer::add_mesh(const Eigen::MatrixX2d& rest, const Eigen::MatrixX3i& F, const std::vector<int>& order,
                       const cv::Mat& picture) {
  MeshBuffers m;
  m.vertices = static_cast<GLsizei>(rest.rows());
  std::vector<GLuint> indices;
  indices.reserve(static_cast<size_t>(3 * F.rows()));
  for (Eigen::Index k = 0; k < F.rows(); ++k) {
    const Eigen::Index f = order.empty() ? k : order[static_cast<size_t>(k)];
    for (int c = 0; c < 3; ++c) indices.push_back(static_cast<GLuint>(F(f, c)));
  }
  m.count = static_cast<GLsizei>(indices.size());
  m.size = {static_cast<float>(picture.cols), static_cast<float>(picture.rows)};

  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  const std::vector<float> r = floats(rest);
  glGenBuffers(1, &m.positions); // rewritten every frame
  glBindBuffer(GL_ARRAY_BUFFER, m.positions);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(r.size() * sizeof(float)), r.data(), GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glGenBuffers(1, &m.rest);
  glBindBuffer(GL_ARRAY_BUFFER, m.rest);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(r.size() * sizeof(float)), r.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glGenBuffers(1, &m.indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
               GL_STATIC_DRAW);
  glBindVertexArray(0);

  meshes_.push_back(m);
  const int mesh = static_cast<int>(meshes_.size()) - 1;
  add_picture(mesh, picture);
  return mesh;
}

int Renderer::add_picture(int mesh, const cv::Mat& picture) {
  MeshBuffers& m = meshes_.at(static_cast<size_t>(mesh));
  // The shader maps rest positions into the picture by the first one's size.
  const bool other_size =
      !m.textures.empty() && (picture.cols != static_cast<int>(m.size.x) || picture.rows != static_cast<int>(m.size.y));
  if (picture.type() != CV_8UC4 || other_size)
    throw std::invalid_argument("add_picture: not a BGRA picture of the mesh's first picture's size");
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  const cv::Mat bgra = picture.isContinuous() ? picture : picture.clone();
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, bgra.cols, bgra.rows, 0, GL_BGRA, GL_UNSIGNED_BYTE, bgra.data);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  m.textures.push_back(texture);
  return static_cast<int>(m.textures.size()) - 1;
}

void Renderer::show_picture(int mesh, int picture) {
  MeshBuffers& m = meshes_.at(static_cast<size_t>(mesh));
  if (picture < 0 || picture >= static_cast<int>(m.textures.size()))
    throw std::out_of_range("show_picture: no picture " + std::to_string(picture));
  m.shown = picture;
}

void Renderer::set_positions(int mesh, const Eigen::MatrixX2d& V) {
  const MeshBuffers& m = meshes_.at(static_cast<size_t>(mesh));
  if (V.rows() != m.vertices) throw std::runtime_error("set_positions: the vertex count changed");
  const std::vector<float> p = floats(V);
  glBindBuffer(GL_ARRAY_BUFFER, m.positions);
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(p.size() * sizeof(float)), p.data());
}

void Renderer::place(int mesh, const Placement& at, bool visible) {
  MeshBuffers& m = meshes_.at(static_cast<size_t>(mesh));
  m.at = at, m.visible = visible;
}

void Renderer::set_lines(const std::vector<LineVertex>& lines) {
  glBindBuffer(GL_ARRAY_BUFFER, line_buffer_);
  const auto n = static_cast<GLsizei>(lines.size());
  if (n > line_capacity_) { // grows only: the buffer is reused from frame to frame
    line_capacity_ = std::max(n, 2 * line_capacity_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(line_capacity_ * sizeof(LineVertex)), nullptr,
                 GL_DYNAMIC_DRAW);
  }
  if (n > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(n * sizeof(LineVertex)), lines.data());
  line_count_ = n;
}

void Renderer::draw(int width, int height, glm::vec2 screen, bool wireframe) const {
  glViewport(0, 0, width, height);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  const glm::mat4 to_clip = glm::ortho(0.0f, screen.x, screen.y, 0.0f);
  const MeshUniforms& u = mesh_uniforms_;
  glUseProgram(mesh_program_);
  glUniformMatrix4fv(u.screen, 1, GL_FALSE, glm::value_ptr(to_clip));
  glUniform1i(u.picture, 0);
  glUniform4f(u.colour, 0.2f, 0.2f, 0.2f, 0.35f);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  // Screen pixels to framebuffer pixels, rows bottom up.
  const glm::vec2 pixel(static_cast<float>(width) / screen.x, static_cast<float>(height) / screen.y);
  glEnable(GL_SCISSOR_TEST);
  for (const auto& m : meshes_) {
    if (!m.visible) continue;
    const glm::vec4 box = glm::clamp(m.at.box, glm::vec4(0), glm::vec4(screen, screen));
    glScissor(static_cast<GLint>(box.x * pixel.x), static_cast<GLint>((screen.y - box.w) * pixel.y),
              static_cast<GLsizei>((box.z - box.x) * pixel.x), static_cast<GLsizei>((box.w - box.y) * pixel.y));
    glUniform2f(u.scale, m.at.scale.x, m.at.scale.y);
    glUniform2f(u.offset, m.at.offset.x, m.at.offset.y);
    glUniform2f(u.size, m.size.x, m.size.y);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, m.textures[static_cast<size_t>(m.shown)]);
    glBindVertexArray(m.vao);
    glUniform1i(u.wire, 0);
    glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
    if (wireframe) {
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      glUniform1i(u.wire, 1);
      glDrawElements(GL_TRIANGLES, m.count, GL_UNSIGNED_INT, nullptr);
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
  }
  glDisable(GL_SCISSOR_TEST); // the lines come clipped (scene_overlay), the correspondences across
  glUseProgram(line_program_);
  glUniformMatrix4fv(line_screen_, 1, GL_FALSE, glm::value_ptr(to_clip));
  glBindVertexArray(line_vao_);
  // Wide lines are a compatibility feature: a core context may draw them 1 pixel wide, still readable.
  glLineWidth(2.0f);
  glDrawArrays(GL_LINES, 0, line_count_);
  glBindVertexArray(0);
}

} // namespace retarget2d::viewer
