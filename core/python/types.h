#pragma once
// What the Python module holds: the core's objects with the file each came from (for error messages), and
// the retargeter with the picture its frames are rendered from; and the meshes' matrices as Python gets them.
#include "retarget2d/io/sequence_io.h"
#include "retarget2d/mesh/mesh.h"
#include "retarget2d/transfer/retargeter.h"
#include "retarget2d/transfer/target_from_image.h"

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

namespace retarget2d::python {

namespace py = pybind11;
using namespace pybind11::literals;

struct ReferenceSequence {
  Sequence sequence;
  std::string path;
};

struct TargetDrawing {
  TargetCharacter character;
  std::string path;
};

struct Transfer2D {
  std::unique_ptr<Retargeter> retargeter;
  cv::Mat texture, flanks; // the target's, for write()
};

// A mesh as Python gets it: V  #V by 2 positions, F  #F by 3 vertex indices.
struct MeshMatrices {
  Eigen::MatrixX2d V;
  Eigen::MatrixX3i F;
};
inline MeshMatrices matrices(const Mesh& mesh) {
  MeshMatrices m;
  mesh_to_matrices(mesh, m.V, m.F);
  return m;
}

void bind_io(py::module_& m);
void bind_transfer(py::module_& m);

} // namespace retarget2d::python
