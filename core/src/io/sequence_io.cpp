#include "retarget2d/io/sequence_io.h"

#include "retarget2d/error.h"
#include "retarget2d/io/atomic_file.h"
#include "retarget2d/io/mesh_io.h"
#include "retarget2d/mesh/cotan_laplacian.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace retarget2d {
namespace {

namespace fs = std::filesystem;

// Positions and faces of an OBJ, read directly: frames are many and only need these.
void read_obj(const std::string& path, Eigen::MatrixX2d& V, std::vector<Eigen::Vector3i>& F) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read");
  std::vector<Eigen::Vector2d> v;
  F.clear();
  std::string line;
  while (std::getline(in, line)) {
    if (line.size() < 2 || line[1] != ' ') continue;
    std::istringstream s(line.substr(2));
    if (line[0] == 'v') {
      double x, y;
      if (!(s >> x >> y)) throw InputError(path + ": unreadable vertex line '" + line + "'");
      if (!std::isfinite(x) || !std::isfinite(y)) throw InputError(path + ": a vertex coordinate is not finite");
      v.emplace_back(x, y);
    } else if (line[0] == 'f') {
      Eigen::Vector3i f;
      std::string corner;
      int k = 0;
      while (s >> corner) {
        if (k == 3) throw InputError(path + ": a face is not a triangle");
        f(k++) = std::stoi(corner) - 1; // "a", "a/t" and "a/t/n" all start with the vertex index
      }
      if (k != 3) throw InputError(path + ": a face is not a triangle");
      F.push_back(f);
    }
  }
  V.resize(static_cast<Eigen::Index>(v.size()), 2);
  for (size_t i = 0; i < v.size(); ++i) V.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
}

} // namespace

bool natural_less(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t i2 = i, j2 = j;
      while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
      while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
      const std::string x = a.substr(i, i2 - i), y = b.substr(j, j2 - j);
      const size_t zx = x.find_first_not_of('0'), zy = y.find_first_not_of('0');
      const std::string nx = zx == std::string::npos ? "" : x.substr(zx),
                        ny = zy == std::string::npos ? "" : y.substr(zy);
      if (nx.size() != ny.size()) return nx.size() < ny.size();
      if (nx != ny) return nx < ny;
      i = i2, j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i, ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

Sequence read_sequence(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir + ": not a folder");
  std::vector<std::string> files;
  bool has_base = false;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".obj") continue;
    if (name == "base.obj")
      has_base = true;
    else
      files.push_back(name);
  }
  std::sort(files.begin(), files.end(), natural_less);
  if (files.empty()) throw InputError(dir + ": no frame (*.obj other than base.obj) in the sequence");
  Sequence seq;
  const std::string base_file = dir + "/" + (has_base ? "base.obj" : files.front());
  seq.base = read_mesh(base_file);
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F0;
  mesh_to_matrices(seq.base, V0, F0);
  if (!V0.allFinite()) throw InputError(base_file + ": a vertex coordinate is not finite");
  const Eigen::VectorXd area = signed_areas(V0, F0);
  for (Eigen::Index f = 0; f < F0.rows(); ++f)
    if (std::abs(area(f)) <= 1e-12 * std::max(1.0, V0.cwiseAbs().maxCoeff() * V0.cwiseAbs().maxCoeff()))
      throw InputError(base_file + ": triangle " + std::to_string(f + 1) + " has zero area in the base pose");
  if (files.size() < 2) throw InputError(dir + ": a single frame is no motion (at least two are needed)");
  for (const std::string& name : files) {
    const std::string path = dir + "/" + name;
    Eigen::MatrixX2d V;
    std::vector<Eigen::Vector3i> F;
    read_obj(path, V, F);
    if (V.rows() != V0.rows())
      throw InputError(path + ": " + std::to_string(V.rows()) + " vertices, the base pose (" + base_file + ") has " +
                       std::to_string(V0.rows()));
    bool same = F.size() == static_cast<size_t>(F0.rows());
    for (size_t f = 0; same && f < F.size(); ++f) same = F[f] == F0.row(static_cast<Eigen::Index>(f)).transpose();
    if (!same) throw InputError(path + ": its face list differs from the base pose's (" + base_file + ")");
    seq.frames.push_back(V);
    seq.frame_files.push_back(name);
  }
  return seq;
}

void write_sequence(const std::string& dir, const Mesh& base, const std::vector<Eigen::MatrixX2d>& frames) {
  Eigen::MatrixX2d V0;
  Eigen::MatrixX3i F;
  mesh_to_matrices(base, V0, F);
  auto write = [&](const std::string& path, const Eigen::MatrixX2d& V, bool texcoords) {
    write_atomically(path, [&](const std::string& tmp) {
      std::FILE* f = std::fopen(tmp.c_str(), "wb");
      if (!f) throw InputError(path + ": cannot be written");
      char buf[96];
      std::string out;
      for (Eigen::Index i = 0; i < V.rows(); ++i) {
        std::snprintf(buf, sizeof buf, "v %.3f %.3f 0\n", V(i, 0), V(i, 1));
        out += buf;
      }
      if (texcoords)
        for (const auto vh : base.vertices()) {
          const auto t = base.texcoord2D(vh);
          std::snprintf(buf, sizeof buf, "vt %.6f %.6f\n", t[0], t[1]);
          out += buf;
        }
      for (Eigen::Index i = 0; i < F.rows(); ++i) {
        const int a = F(i, 0) + 1, b = F(i, 1) + 1, c = F(i, 2) + 1;
        if (texcoords)
          std::snprintf(buf, sizeof buf, "f %d/%d %d/%d %d/%d\n", a, a, b, b, c, c);
        else
          std::snprintf(buf, sizeof buf, "f %d %d %d\n", a, b, c);
        out += buf;
      }
      const bool ok = std::fwrite(out.data(), 1, out.size(), f) == out.size();
      if ((std::fclose(f) != 0) || !ok) throw InputError(path + ": cannot be written");
    });
  };
  write(dir + "/base.obj", V0, base.has_vertex_texcoords2D());
  for (size_t k = 0; k < frames.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%04zu.obj", k + 1);
    write(dir + name, frames[k], false);
  }
}

} // namespace retarget2d
