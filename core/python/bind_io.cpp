// Reading the inputs: reference sequences, target drawings, skeletons.
#include "types.h"

#include "retarget2d/error.h"
#include "retarget2d/image/read_image.h"
#include "retarget2d/io/skeleton_json.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace retarget2d::python {
void bind_io(py::module_& m) {
  // Bad input (a file, a value): the message names it, as on the command line.
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  py::class_<Skeleton::Node>(m, "Node")
      .def_readonly("id", &Skeleton::Node::id)
      .def_readonly("x", &Skeleton::Node::x)
      .def_readonly("y", &Skeleton::Node::y)
      .def_property_readonly("label", [](const Skeleton::Node& n) { return std::string(1, n.label); })
      .def_readonly("radius", &Skeleton::Node::radius)
      .def("__repr__", [](const Skeleton::Node& n) {
        return "<Node " + std::to_string(n.id) + " " + n.label + " (" + std::to_string(n.x) + ", " +
               std::to_string(n.y) + ")>";
      });
  py::class_<Skeleton::Bone>(m, "Bone")
      .def_readonly("id", &Skeleton::Bone::id)
      .def_readonly("start", &Skeleton::Bone::from)
      .def_readonly("end", &Skeleton::Bone::to)
      .def_readonly("path", &Skeleton::Bone::path, "#P by 2 points from the start node to the end node")
      .def_property_readonly("length", &bone_length);
  py::class_<Skeleton>(m, "Skeleton")
      .def_readonly("nodes", &Skeleton::nodes)
      .def_readonly("bones", &Skeleton::bones)
      .def("to_json", &skeleton_to_json, "retarget2d.skeleton/1")
      .def("write", &write_skeleton, py::arg("path"), "writes retarget2d.skeleton/1, whole or not at all");

  py::class_<ReferenceSequence>(m, "Sequence", "a reference motion: a base pose and its frames, one face list")
      .def_readonly("path", &ReferenceSequence::path)
      .def_property_readonly("vertices", [](const ReferenceSequence& s) { return matrices(s.sequence.base).V; },
                             "#V by 2 base pose positions")
      .def_property_readonly("faces", [](const ReferenceSequence& s) { return matrices(s.sequence.base).F; },
                             "#F by 3 vertex indices")
      .def_property_readonly(
          "frames", [](const ReferenceSequence& s) -> const auto& { return s.sequence.frames; },
          py::return_value_policy::reference_internal, "per frame, #V by 2 positions (read-only views)")
      .def_property_readonly("frame_files", [](const ReferenceSequence& s) { return s.sequence.frame_files; })
      .def("__len__", [](const ReferenceSequence& s) { return s.sequence.frames.size(); });
  m.def(
      "read_sequence", [](const std::string& path) { return ReferenceSequence{read_sequence(path), path}; },
      py::arg("path"), "reads a SEQUENCE folder of OBJ frames (base.obj the base pose); InputError if it is bad");

  py::class_<TargetDrawing>(m, "Target", "a target drawing: its quality mesh and its skeleton")
      .def_readonly("path", &TargetDrawing::path)
      .def_property_readonly("vertices", [](const TargetDrawing& t) { return matrices(t.character.mesh.mesh).V; },
                             "#V by 2 positions, the drawing's pixels")
      .def_property_readonly("faces", [](const TargetDrawing& t) { return matrices(t.character.mesh.mesh).F; },
                             "#F by 3 vertex indices")
      .def_property_readonly("skeleton", [](const TargetDrawing& t) { return t.character.skeleton; })
      .def_property_readonly("size", [](const TargetDrawing& t) {
        return py::make_tuple(t.character.texture.cols, t.character.texture.rows);
      }, "the drawing's width and height, pixels");
  m.def(
      "read_target",
      [](const std::string& path, int triangles) {
        TargetOptions options;
        options.triangles = triangles;
        return TargetDrawing{target_from_image(read_image(path), path, options), path};
      },
      py::arg("path"), py::arg("triangles") = 2000,
      "reads a character drawing and meshes it (about `triangles` triangles, legs slit apart) with its skeleton");
}

} // namespace retarget2d::python
