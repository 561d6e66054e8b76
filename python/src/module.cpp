// quatray._quatray: the C++ side of the Python module (python/quatray/ is the rest).
// Each call goes through the app layer (app/moment.hpp, app/explain_json.hpp) that the
// command line uses, so a render is the pixels `quatray render` writes and explain the
// JSON `explain --json` prints.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "app/explain_json.hpp"
#include "app/moment.hpp"
#include "arrays.hpp"
#include "geometry/stop.hpp"
#include "image/image_file.hpp"
#include "released_call.hpp"
#include "scene/diagnostics.hpp"
#include "scene_handle.hpp"

namespace py = pybind11;

namespace quatray::python {

namespace {

/// The loader's options; its warnings are added to `warnings` (on the worker thread:
/// Python hears of them once the call is back, as warnings.warn).
LoadOptions load_options(std::vector<std::string> sets, std::string lang,
                         std::vector<std::string> allowed, std::vector<std::string>& warnings) {
  LoadOptions options{std::move(allowed), std::move(sets), std::nullopt, std::move(lang), {}, {}};
  options.warn = [&warnings](const std::string& line) { warnings.push_back(line); };
  return options;
}

/// (handle, warnings): the scene and what its loading warned of.
using Loaded = std::pair<SceneHandle, std::vector<std::string>>;

Loaded load(const std::string& path, std::vector<std::string> sets, std::string lang,
            std::vector<std::string> allowed) {
  std::vector<std::string> warnings;
  const LoadOptions options =
      load_options(std::move(sets), std::move(lang), std::move(allowed), warnings);
  std::optional<Scene> scene;
  run_released([&](const std::atomic<bool>&) { scene = load_scene_or_model(path, options); });
  return {SceneHandle(std::move(*scene)), std::move(warnings)};
}

Loaded loads(std::string text, const std::string& path, std::vector<std::string> sets,
             std::string lang, std::vector<std::string> allowed) {
  std::vector<std::string> warnings;
  const LoadOptions options =
      load_options(std::move(sets), std::move(lang), std::move(allowed), warnings);
  std::optional<Scene> scene;
  run_released(
      [&](const std::atomic<bool>&) { scene = load_scene_text(std::move(text), path, options); });
  return {SceneHandle(std::move(*scene)), std::move(warnings)};
}

struct RenderArgs {
  std::optional<double> time;
  ImageRequest request;
  bool labels = true;
};

/// The image at a moment, as `quatray render` makes it (its default moment: output.time),
/// from the scene's kept instances; the labels' warnings are added to `warnings`.
Image render_image(const SceneHandle& handle, const RenderArgs& args, RenderSettings& settings,
                   std::vector<std::string>& warnings) {
  const Scene& scene = handle.scene();
  settings = render_settings(scene, args.request);
  Image image;
  run_released([&](const std::atomic<bool>& stop) {
    handle.check_for_images();
    RenderSettings s = settings;
    s.stop = &stop;
    RenderStats stats;
    const MomentOptions moment{"", args.labels,
                               [&warnings](const std::string& w) { warnings.push_back(w); }};
    const double t = args.time.value_or(scene.output.time);
    handle.with_instances(
        t, stop, [&](const InstancedScene& instances, const std::vector<PosedNode>&) {
          image = render_posed(scene, instances, s, scene.animation.fps, moment, stats);
        });
  });
  return image;
}

RenderArgs render_args(std::optional<double> time, std::optional<int> width,
                       std::optional<int> height, std::optional<int> samples,
                       std::optional<bool> alpha, bool labels) {
  RenderArgs args;
  args.time = time;
  args.request.width = width;
  args.request.height = height;
  args.request.samples = samples;
  args.request.alpha = alpha;
  args.labels = labels;
  return args;
}

/// (image, warnings): the array and the labels' warnings.
py::tuple render(const SceneHandle& handle, std::optional<double> time, std::optional<int> width,
                 std::optional<int> height, std::optional<int> samples, std::optional<bool> alpha,
                 bool labels, bool linear) {
  RenderSettings settings;
  std::vector<std::string> warnings;
  Image image = render_image(handle, render_args(time, width, height, samples, alpha, labels),
                             settings, warnings);
  py::array array =
      linear ? linear_array(std::move(image), settings.alpha) : rgba8_array(image, settings.alpha);
  return py::make_tuple(std::move(array), warnings);
}

/// (PNG bytes, warnings).
py::tuple render_png(const SceneHandle& handle, std::optional<double> time,
                     std::optional<int> width, std::optional<int> height,
                     std::optional<int> samples, std::optional<bool> alpha, bool labels) {
  RenderSettings settings;
  std::vector<std::string> warnings;
  const Image image = render_image(handle, render_args(time, width, height, samples, alpha, labels),
                                   settings, warnings);
  std::vector<unsigned char> png;
  {
    py::gil_scoped_release released;
    png = png_bytes(image, settings.alpha);
  }
  return py::make_tuple(py::bytes(reinterpret_cast<const char*>(png.data()), png.size()), warnings);
}

std::string explain_json(const SceneHandle& handle, std::optional<double> time) {
  const Scene& scene = handle.scene();
  std::string json;
  run_released([&](const std::atomic<bool>&) {
    write_explain_json(scene, time.value_or(scene.output.time), scene.animation.fps,
                       [&](const std::string& piece) { json += piece; });
  });
  return json;
}

py::tuple export_mesh(const SceneHandle& handle, std::optional<double> time) {
  const Scene& scene = handle.scene();
  MeshArrays arrays;
  run_released([&](const std::atomic<bool>&) {
    const WorldMesh mesh(scene, time.value_or(scene.output.time));
    arrays = mesh_arrays(mesh);
  });
  return mesh_tuple(std::move(arrays));
}

/// The scene's parameters in file order: name, value, vector, min, max, step, label.
py::list params(const SceneHandle& handle) {
  py::list out;
  for (const Param& p : handle.scene().params) {
    py::dict d;
    d["name"] = p.name;
    d["value"] = p.value;
    d["vector"] = p.vector;
    d["min"] = p.min;
    d["max"] = p.max;
    d["step"] = p.step;
    d["label"] = p.label.empty() ? p.name : p.label;
    out.append(d);
  }
  return out;
}

void translate_errors() {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const SceneError& e) {
      const py::object type = py::module_::import("quatray._errors").attr("SceneError");
      const py::object error = type(e.messages);
      PyErr_SetObject(type.ptr(), error.ptr());
    } catch (const UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.message.c_str());
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
}

}  // namespace

}  // namespace quatray::python

PYBIND11_MODULE(_quatray, m) {
  using namespace quatray::python;
  m.doc() = "quatray's renderer and scene loader (use the package quatray, not this module)";
  install_stop_flag();
  translate_errors();
  py::class_<SceneHandle>(m, "SceneHandle")
      .def_property_readonly("name", [](const SceneHandle& h) { return h.scene().name; })
      .def_property_readonly("source_path",
                             [](const SceneHandle& h) { return h.scene().source_path; })
      .def_property_readonly("time", [](const SceneHandle& h) { return h.scene().output.time; })
      .def_property_readonly("fps", [](const SceneHandle& h) { return h.scene().animation.fps; })
      .def_property_readonly("duration",
                             [](const SceneHandle& h) { return h.scene().animation.duration; })
      .def_property_readonly("width", [](const SceneHandle& h) { return h.scene().output.width; })
      .def_property_readonly("height", [](const SceneHandle& h) { return h.scene().output.height; })
      .def_property_readonly("params", &params)
      .def_property_readonly("builds", &SceneHandle::builds)
      .def("render", &render, py::arg("time"), py::arg("width"), py::arg("height"),
           py::arg("samples"), py::arg("alpha"), py::arg("labels"), py::arg("linear"))
      .def("render_png", &render_png, py::arg("time"), py::arg("width"), py::arg("height"),
           py::arg("samples"), py::arg("alpha"), py::arg("labels"))
      .def("explain_json", &explain_json, py::arg("time"))
      .def("export", &export_mesh, py::arg("time"));
  m.def("load", &load, py::arg("path"), py::arg("sets"), py::arg("lang"), py::arg("allowed"));
  m.def("loads", &loads, py::arg("text"), py::arg("path"), py::arg("sets"), py::arg("lang"),
        py::arg("allowed"));
}
