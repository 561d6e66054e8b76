// quatray._quatray: the C++ side of the Python module (python/quatray/ is the rest).
// Each call goes through the app layer (app/moment.hpp, app/explain_json.hpp) that the
// command line uses, so a render is the pixels `quatray render` writes and explain the
// JSON `explain --json` prints.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <optional>

#include "app/explain_json.hpp"
#include "app/moment.hpp"
#include "arrays.hpp"
#include "geometry/stop.hpp"
#include "image/image_file.hpp"
#include "overlay/labels.hpp"
#include "released_call.hpp"
#include "scene/diagnostics.hpp"

namespace py = pybind11;

namespace quatray::python {

namespace {

/// A loaded scene as Python holds it: immutable once loaded (a new --set value is a new
/// load), shared so that a render in progress keeps its scene whatever Python does.
class SceneHandle {
 public:
  explicit SceneHandle(Scene scene) : scene_(std::make_shared<const Scene>(std::move(scene))) {}

  std::shared_ptr<const Scene> scene() const { return scene_; }

  /// The labels' markup and fonts, checked before the first image, as the command line
  /// checks them before any (load_scene_for_images). Called off the GIL.
  void check_for_images() const {
    std::call_once(labels_checked_->flag, [&] { check_labels(*scene_); });
  }

 private:
  std::shared_ptr<const Scene> scene_;
  struct Once {
    std::once_flag flag;
  };
  std::shared_ptr<Once> labels_checked_ = std::make_shared<Once>();
};

LoadOptions load_options(std::vector<std::string> sets, std::string lang,
                         std::vector<std::string> allowed) {
  return LoadOptions{std::move(allowed), std::move(sets), std::nullopt, std::move(lang)};
}

SceneHandle load(const std::string& path, std::vector<std::string> sets, std::string lang,
                 std::vector<std::string> allowed) {
  const LoadOptions options = load_options(std::move(sets), std::move(lang), std::move(allowed));
  std::optional<Scene> scene;
  run_released([&](const std::atomic<bool>&) { scene = load_scene_or_model(path, options); });
  return SceneHandle(std::move(*scene));
}

SceneHandle loads(std::string text, const std::string& path, std::vector<std::string> sets,
                  std::string lang, std::vector<std::string> allowed) {
  const LoadOptions options = load_options(std::move(sets), std::move(lang), std::move(allowed));
  std::optional<Scene> scene;
  run_released(
      [&](const std::atomic<bool>&) { scene = load_scene_text(std::move(text), path, options); });
  return SceneHandle(std::move(*scene));
}

struct RenderArgs {
  std::optional<double> time;
  ImageRequest request;
  bool labels = true;
};

/// The image at a moment, as `quatray render` makes it (its default moment: output.time).
Image render_image(const SceneHandle& handle, const RenderArgs& args, RenderSettings& settings) {
  const std::shared_ptr<const Scene> scene = handle.scene();
  settings = render_settings(*scene, args.request);
  Image image;
  run_released([&](const std::atomic<bool>& stop) {
    handle.check_for_images();
    RenderSettings s = settings;
    s.stop = &stop;
    RenderStats stats;
    const MomentOptions moment{"", args.labels, {}};
    image = render_moment(*scene, s, args.time.value_or(scene->output.time), scene->animation.fps,
                          moment, stats);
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

py::array render(const SceneHandle& handle, std::optional<double> time, std::optional<int> width,
                 std::optional<int> height, std::optional<int> samples, std::optional<bool> alpha,
                 bool labels, bool linear) {
  RenderSettings settings;
  Image image =
      render_image(handle, render_args(time, width, height, samples, alpha, labels), settings);
  return linear ? linear_array(std::move(image), settings.alpha)
                : rgba8_array(image, settings.alpha);
}

py::bytes render_png(const SceneHandle& handle, std::optional<double> time,
                     std::optional<int> width, std::optional<int> height,
                     std::optional<int> samples, std::optional<bool> alpha, bool labels) {
  RenderSettings settings;
  const Image image =
      render_image(handle, render_args(time, width, height, samples, alpha, labels), settings);
  std::vector<unsigned char> png;
  {
    py::gil_scoped_release released;
    png = png_bytes(image, settings.alpha);
  }
  return py::bytes(reinterpret_cast<const char*>(png.data()), png.size());
}

std::string explain_json(const SceneHandle& handle, std::optional<double> time) {
  const std::shared_ptr<const Scene> scene = handle.scene();
  std::string json;
  run_released([&](const std::atomic<bool>&) {
    write_explain_json(*scene, time.value_or(scene->output.time), scene->animation.fps,
                       [&](const std::string& piece) { json += piece; });
  });
  return json;
}

py::tuple export_mesh(const SceneHandle& handle, std::optional<double> time) {
  const std::shared_ptr<const Scene> scene = handle.scene();
  MeshArrays arrays;
  run_released([&](const std::atomic<bool>&) {
    const WorldMesh mesh(*scene, time.value_or(scene->output.time));
    arrays = mesh_arrays(mesh);
  });
  return mesh_tuple(std::move(arrays));
}

/// The scene's parameters in file order: name, value, vector, min, max, step, label.
py::list params(const SceneHandle& handle) {
  py::list out;
  for (const Param& p : handle.scene()->params) {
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
      .def_property_readonly("name", [](const SceneHandle& h) { return h.scene()->name; })
      .def_property_readonly("source_path",
                             [](const SceneHandle& h) { return h.scene()->source_path; })
      .def_property_readonly("time", [](const SceneHandle& h) { return h.scene()->output.time; })
      .def_property_readonly("fps", [](const SceneHandle& h) { return h.scene()->animation.fps; })
      .def_property_readonly("duration",
                             [](const SceneHandle& h) { return h.scene()->animation.duration; })
      .def_property_readonly("width", [](const SceneHandle& h) { return h.scene()->output.width; })
      .def_property_readonly("height",
                             [](const SceneHandle& h) { return h.scene()->output.height; })
      .def_property_readonly("params", &params)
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
