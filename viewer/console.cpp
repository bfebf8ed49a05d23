#include "console.h"

#include "retarget2d/error.h"
#include "retarget2d/transfer/bone_changes.h"
#include "retarget2d/transfer/retargeter.h"

#include <pybind11/eigen.h>
#include <pybind11/embed.h>
#include <pybind11/stl.h>

#include <sstream>

namespace py = pybind11;
using namespace pybind11::literals;

namespace retarget2d::viewer {
namespace {

// What `view` reaches while a line runs.
struct View {
  ViewState* state = nullptr;
  const Session* session = nullptr;
};

} // namespace
} // namespace retarget2d::viewer

PYBIND11_EMBEDDED_MODULE(retarget2d_viewer, m) {
  using retarget2d::viewer::View;
  py::register_exception<retarget2d::InputError>(m, "InputError", PyExc_ValueError);
  py::class_<View>(m, "View", "the viewer's state: what the panels show and edit")
      .def_property(
          "frame", [](const View& v) { return v.state->frame; }, [](View& v, int t) { v.state->frame = t; },
          "the frame shown (0-based; clamped to the motion)")
      .def_property_readonly("frames", [](const View& v) { return v.session->retargeter().frames(); })
      .def_property(
          "playing", [](const View& v) { return v.state->playing; }, [](View& v, bool p) { v.state->playing = p; })
      .def_property(
          "fps", [](const View& v) { return v.state->fps; }, [](View& v, float f) { v.state->fps = f; })
      .def_property(
          "eta", [](const View& v) { return v.state->eta; },
          [](View& v, float e) { v.state->eta = e, v.state->match_dirty = true; })
      .def_property(
          "gamma", [](const View& v) { return v.state->gamma; },
          [](View& v, float g) { v.state->gamma = g, v.state->match_dirty = true; })
      .def_property(
          "matcher", [](const View& v) { return v.state->paper ? "paper" : "default"; },
          [](View& v, const std::string& m) {
            retarget2d::check_matcher(m);
            v.state->paper = m == "paper", v.state->match_dirty = true;
          })
      .def_property(
          "beta",
          [](const View& v) -> py::object {
            if (v.state->beta == retarget2d::Beta::Number) return py::float_(v.state->beta_value);
            return py::str(v.state->beta == retarget2d::Beta::Alpha ? "alpha" : "one");
          },
          [](View& v, const py::object& b) {
            const retarget2d::Beta beta = retarget2d::beta_from_string(py::str(b).cast<std::string>());
            v.state->beta = beta.kind, v.state->beta_value = static_cast<float>(beta.value);
            v.state->beta_dirty = true;
          },
          "one, alpha or a positive number")
      .def_property(
          "feet", [](const View& v) { return v.state->feet; },
          [](View& v, bool f) { v.state->feet = f, v.state->transfer_dirty = true; }, "foot placement")
      .def_property(
          "parts", [](const View& v) { return v.state->parts; }, [](View& v, bool p) { v.state->parts = p; },
          "the reference drawn in its near-rigid parts, its joints orange")
      .def_property(
          "zoom", [](const View& v) { return v.state->zoom; },
          [](View& v, float z) {
            using retarget2d::viewer::kMaxZoom, retarget2d::viewer::kMinZoom;
            if (!(z >= kMinZoom && z <= kMaxZoom))
              throw py::value_error("zoom " + std::to_string(z) + ": must be from 0.25 to 16");
            v.state->zoom = z;
          },
          "1 fits both characters; about the middle of each one's half of the screen")
      .def_property(
          "pan", [](const View& v) { return py::make_tuple(v.state->pan_x, v.state->pan_y); },
          [](View& v, std::pair<float, float> p) { v.state->pan_x = p.first, v.state->pan_y = p.second; },
          "(x, y) screen pixels")
      .def(
          "export",
          [](View& v, const std::string& folder, const std::string& formats) {
            if (folder.size() >= v.state->export_dir.size() || formats.size() >= v.state->export_formats.size())
              throw py::value_error("export: the folder's or the formats' name is too long");
            v.state->export_dir = retarget2d::viewer::text_field<512>(folder);
            v.state->export_formats = retarget2d::viewer::text_field<64>(formats);
            v.state->export_dirty = true;
          },
          py::arg("folder"), py::arg("formats") = "png,mp4",
          "every frame with the current settings into FOLDER, as `retarget2d run -o` writes it, after this line")
      .def_property_readonly(
          "vertices", [](const View& v) { return v.session->shown().V; }, "the shown frame's target vertices")
      .def_property_readonly(
          "pairs",
          [](const View& v) {
            py::list out;
            for (const auto& p : v.session->retargeter().match().pairs)
              out.append(py::make_tuple(p.reference, p.target));
            return out;
          },
          "matched (reference, target) node ids");
}

namespace retarget2d::viewer {

Console::Console(const std::string& module_dir) {
  if (!Py_IsInitialized()) py::initialize_interpreter();
  py::module_::import("sys").attr("path").attr("insert")(0, module_dir);
  py::exec("import retarget2d_viewer, io, sys, traceback", py::globals());
  log_.push_back("Python " + py::module_::import("platform").attr("python_version")().cast<std::string>() +
                 ": `view` is the viewer (see dir(view)); import retarget2d for the module");
}

bool Console::run(const std::string& line, ViewState& state, const Session& session) {
  log_.push_back(">>> " + line);
  // One `view` for the process, as there is one interpreter: a line may keep it (`v = view`) for the next.
  static View view;
  view = {&state, &session};
  py::dict scope = py::globals();
  scope["view"] = py::cast(&view, py::return_value_policy::reference);
  py::object out = py::module_::import("io").attr("StringIO")();
  py::module_ sys = py::module_::import("sys");
  const py::object saved_out = sys.attr("stdout"), saved_err = sys.attr("stderr");
  sys.attr("stdout") = out, sys.attr("stderr") = out;
  bool ok = false;
  try { // compiled as Python's own prompt compiles a line: an expression statement echoes its value
    const py::module_ builtins = py::module_::import("builtins");
    builtins.attr("exec")(builtins.attr("compile")(line, "<console>", "single"), scope);
    ok = true;
  } catch (const py::error_already_set& e) {
    py::print(std::string(e.what()).substr(0, std::string(e.what()).find('\n')), "file"_a = out);
  } catch (const std::exception& e) {
    py::print(e.what(), "file"_a = out);
  }
  sys.attr("stdout") = saved_out, sys.attr("stderr") = saved_err;
  std::istringstream text(out.attr("getvalue")().cast<std::string>());
  for (std::string l; std::getline(text, l);) log_.push_back(l);
  return ok;
}

} // namespace retarget2d::viewer
