// The reference's joints, the retargeter and its exports.
#include "types.h"

#include "retarget2d/error.h"
#include "retarget2d/io/joints_json.h"
#include "retarget2d/io/run_export.h"
#include "retarget2d/transfer/character_retargeter.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

namespace retarget2d::python {
namespace {

// Beta as Python spells it: "one", "alpha" or a positive number.
Beta beta_of(const py::object& beta) { return beta_from_string(py::str(beta).cast<std::string>()); }

} // namespace

void bind_transfer(py::module_& m) {
  py::class_<PartBorder>(m, "Border", "where two near-rigid parts meet")
      .def_property_readonly("parts", [](const PartBorder& b) { return py::make_tuple(b.a, b.b); })
      .def_readonly("joint", &PartBorder::joint, "a joint (else a seam: parts sliding over each other)")
      .def_readonly("point", &PartBorder::point, "the hinge, or the border's middle where it has none")
      .def_readonly("turn", &PartBorder::turn, "degrees, one part against the other over the motion")
      .def_readonly("length", &PartBorder::length)
      .def_readonly("thickness", &PartBorder::thickness, "the shape's at the border's middle");
  py::class_<MotionJoints>(m, "Joints", "the reference's motion joints and its corrected skeleton")
      .def_readonly("parts", &MotionJoints::parts, "#F near-rigid part per face")
      .def_property_readonly("skeleton", [](const MotionJoints& j) { return j.corrected.skeleton; })
      .def_readonly("extracted", &MotionJoints::extracted, "the skeleton before the motion corrected it")
      .def_readonly("tracks", &MotionJoints::tracks, "per frame, #nodes by 2 (the skeleton's node order)")
      .def_readonly("borders", &MotionJoints::borders, "between parts: the joints and the seams")
      .def("to_json", &joints_to_json, "retarget2d.joints/1");
  m.def(
      "motion_joints",
      [](const ReferenceSequence& s) {
        try {
          return motion_joints(s.sequence);
        } catch (const InputError& e) {
          rethrow_with_file(s.path, e);
        }
      },
      py::arg("reference"), "the reference's near-rigid parts, joints and corrected skeleton (method 1.2)");

  py::class_<RetargetFrame>(m, "Frame", "one retargeted frame")
      .def_readonly("vertices", &RetargetFrame::V, "#V by 2 target positions")
      .def_readonly("nodes", &RetargetFrame::nodes, "#nodes by 2 transfer skeleton nodes")
      .def_readonly("flipped", &RetargetFrame::flipped, "triangles turned over")
      .def_readonly("untangled", &RetargetFrame::untangled)
      .def_readonly("energy", &RetargetFrame::energy)
      .def_readonly("solve_ms", &RetargetFrame::solve_ms);

  py::class_<Transfer2D>(m, "Retargeter", "the reference's motion onto the target, built once, a frame at a time")
      .def(py::init([](const ReferenceSequence& reference, const TargetDrawing& target, double eta, double gamma,
                       const py::object& beta, const std::string& transfer, const std::string& matcher) {
             RetargetOptions options;
             options.match.eta = eta, options.match.gamma = gamma;
             options.beta = beta_of(beta);
             options.transfer = transfer_from_string(transfer);
             options.matcher = matcher;
             return Transfer2D{character_retargeter(reference.sequence, target.character, options, reference.path,
                                                    target.path),
                               target.character.texture, target.character.flanks};
           }),
           py::arg("reference"), py::arg("target"), py::arg("eta") = 0.5, py::arg("gamma") = 0.5,
           py::arg("beta") = "one", py::arg("transfer") = "rotations", py::arg("matcher") = "default")
      .def("__len__", [](const Transfer2D& t) { return t.retargeter->frames(); })
      .def(
          "frame", [](const Transfer2D& t, int frame) { return t.retargeter->frame(frame); }, py::arg("t"),
          "the target in reference frame t (0-based); IndexError past the motion")
      .def("set_weights", [](Transfer2D& t, double eta, double gamma) { t.retargeter->set_weights(eta, gamma); },
           py::arg("eta"), py::arg("gamma"), "new matching weights: re-matches; the factor is kept")
      .def("set_matcher", [](Transfer2D& t, const std::string& name) { t.retargeter->set_matcher(name); },
           py::arg("matcher"), "default or paper: re-matches (the weights pick the paper matcher's pairs)")
      .def("set_beta", [](Transfer2D& t, const py::object& beta) { t.retargeter->set_beta(beta_of(beta)); },
           py::arg("beta"), "a new cross-bone scale: only each frame's right-hand side changes")
      .def(
          "set_transfer",
          [](Transfer2D& t, const std::string& name) { t.retargeter->set_transfer(transfer_from_string(name)); },
          py::arg("transfer"), "rotations or feet (foot placement refactorises once)")
      .def_property_readonly(
          "faces", [](const Transfer2D& t) { return matrices(t.retargeter->target()).F; }, "#F by 3 the target's faces")
      .def_property_readonly(
          "joints", [](const Transfer2D& t) -> const MotionJoints& { return t.retargeter->joints(); },
          py::return_value_policy::reference_internal)
      .def_property_readonly("target_skeleton", [](const Transfer2D& t) { return t.retargeter->transfer_skeleton(); },
                             "the skeleton Frame.nodes index")
      .def_property_readonly("pairs", [](const Transfer2D& t) {
        py::list out;
        for (const auto& p : t.retargeter->match().pairs)
          out.append(py::dict("reference"_a = p.reference, "target"_a = p.target, "score"_a = p.score,
                              "confidence"_a = p.confidence));
        return out;
      }, "the matched node pairs (node ids)")
      .def_property_readonly("confidence", [](const Transfer2D& t) { return t.retargeter->match().confidence; })
      .def(
          "write",
          [](const Transfer2D& t, const std::string& outdir, const std::string& formats) {
            RunExport e = run_export_formats(formats);
            e.flanks = t.flanks;
            const RunReport r = write_run(*t.retargeter, t.texture, outdir, e);
            return py::dict("frames"_a = r.frames, "flipped"_a = r.flipped, "solve_ms"_a = r.solve_ms);
          },
          py::arg("outdir"), py::arg("formats") = "obj,png,mp4",
          "every frame into OUTDIR as `retarget2d run` writes it (obj, png, mp4, gif), whole or not at all");
}

} // namespace retarget2d::python
