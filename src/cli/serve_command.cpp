// quatray serve: the interactive explorer. The HTTP side is serve/server.hpp; here is
// what its scene endpoints answer, made by the functions `render` and `explain --json`
// run, so /render.png and /explain.json are what those commands write, byte for byte.
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "app/explain_json.hpp"
#include "app/json_text.hpp"
#include "cli/commands.hpp"
#include "cli/interrupt.hpp"
#include "cli/render_setup.hpp"
#include "cli/served_scene.hpp"
#include "image/image_file.hpp"
#include "render/pick.hpp"
#include "scene/label_template.hpp"
#include "serve/server.hpp"
#include "serve/watch.hpp"

namespace quatray {

namespace {

using serve::MomentQuery;
using serve::Reply;
using serve::text_reply;

/// The options `render` or `explain` would get for this query: serve's own --set
/// values, then the query's (a later value wins); a missing t is 0, not output.time.
Options options_for(const Options& served, const MomentQuery& q) {
  Options o = served;
  o.sets.insert(o.sets.end(), q.sets.begin(), q.sets.end());
  o.time = q.t.value_or(0.0);
  o.width = q.width;
  o.height = q.height;
  o.samples = q.samples;
  if (!q.lang.empty()) {
    if (!is_language_code(q.lang))
      throw UsageError{"lang: not a language code (" + std::string(kLanguageCodeForm) +
                       "): " + q.lang};
    o.lang = q.lang;
  }
  return o;
}

std::string lines_of(const std::vector<std::string>& messages) {
  std::string out;
  for (const std::string& m : messages) out += (out.empty() ? "" : "\n") + m;
  return out;
}

/// Runs `make`, turning what loading and rendering throw into answers: 400 for a query
/// the scene does not take, 422 while the scene does not load.
Reply answer(const std::function<Reply()>& make) {
  try {
    return make();
  } catch (const UsageError& e) {
    return text_reply(400, e.message);
  } catch (const SceneError& e) {
    return text_reply(422, lines_of(e.messages));
  } catch (const Interrupted&) {
    throw serve::Superseded{};
  } catch (const std::exception& e) {
    return text_reply(500, e.what());
  }
}

Reply render_png(ServedScene& scenes, const Options& served, const MomentQuery& q,
                 const std::atomic<bool>& cancel) {
  return answer([&] {
    using Clock = std::chrono::steady_clock;
    const auto ms = [](Clock::time_point a, Clock::time_point b) {
      return std::chrono::duration<double, std::milli>(b - a).count();
    };
    const Clock::time_point start = Clock::now();
    Clock::time_point posed_at, rendered_at;
    const Options o = options_for(served, q);
    Image image;
    bool alpha = false;
    scenes.with_scene(o, [&](const Scene& scene, const InstancedScene& instances) {
      posed_at = Clock::now();
      RenderSettings settings = settings_for(scene, o);
      settings.stop = &cancel;
      alpha = settings.alpha;
      RenderStats stats;
      image = render_posed(scene, instances, settings, fps_for(scene, o), moment_options(o), stats);
      rendered_at = Clock::now();
    });
    // Superseded while its labels were drawn: a newer request waits for this one to end.
    if (cancel) throw serve::Superseded{};
    const std::vector<unsigned char> png = png_bytes(image, alpha);
    // Where a request's time goes (the latency benchmark reads it): the scene loaded or
    // re-posed, the picture traced with its labels, the PNG encoded.
    char timing[128];
    std::snprintf(timing, sizeof timing, "scene;dur=%.1f, render;dur=%.1f, png;dur=%.1f",
                  ms(start, posed_at), ms(posed_at, rendered_at), ms(rendered_at, Clock::now()));
    return Reply{200, "image/png", std::string(png.begin(), png.end()), timing, {}};
  });
}

/// Where in the explain layout (nodes in scene order, each node's copies after it) the
/// node or copy `hit` is.
std::size_t report_index(const Scene& scene, const Pick& hit) {
  std::size_t index = 0;
  for (int i = 0; i < hit.node; ++i) {
    const int set = scene.nodes[i].instance_set;
    index += 1 + (set < 0 ? 0 : scene.instance_sets[set].size());
  }
  return index + (hit.copy < 0 ? 0 : 1 + static_cast<std::size_t>(hit.copy));
}

/// /api/pick: {"hit": true, "index": K, "node": NAME, "copy": C or null, "distance": D,
/// "point": [x, y, z]} for the node (or copy) the camera ray through (x, y) meets first,
/// K its place in /explain.json's nodes and NAME its name there; {"hit": false, ...
/// null} when the ray meets nothing.
Reply pick_reply(ServedScene& scenes, const Options& served, const MomentQuery& q) {
  return answer([&] {
    const Options o = options_for(served, q);
    std::string out;
    scenes.with_scene(
        o,
        [&](const Scene& scene, const InstancedScene& instances) {
          const RenderSettings settings = settings_for(scene, o);
          const double x = *q.x, y = *q.y;
          if (x < 0 || x > settings.width || y < 0 || y > settings.height)
            throw UsageError{"x, y: (" + json_number(x) + ", " + json_number(y) +
                             ") is outside the " + std::to_string(settings.width) + "x" +
                             std::to_string(settings.height) + " picture"};
          const View view = view_at(scene, instances.time(), instances.posed());
          check_camera_range(scene, view.camera, settings.width, settings.height);
          const std::optional<Pick> hit =
              pick(instances, view.camera, settings.width, settings.height, x, y);
          if (!hit) {
            out = "{\"hit\": false, \"index\": null, \"node\": null, \"copy\": null}\n";
            return;
          }
          const std::string& name = scene.nodes[hit->node].name;
          out = "{\"hit\": true, \"index\": " + std::to_string(report_index(scene, *hit)) +
                ", \"node\": " +
                json_string(hit->copy < 0 ? name : name + "[" + std::to_string(hit->copy) + "]") +
                ", \"copy\": " + (hit->copy < 0 ? "null" : std::to_string(hit->copy)) +
                ", \"distance\": " + json_number(hit->distance) + ", \"point\": [" +
                json_number(hit->point.x) + ", " + json_number(hit->point.y) + ", " +
                json_number(hit->point.z) + "]}\n";
        },
        false);
    return Reply{200, "application/json", out, {}, {}};
  });
}

/// Explain's JSON of the scene `o` asks for, streamed (serve/reply.hpp): from the kept
/// scene when it is the one asked for (the page asks after its first pass, which loaded
/// it), else loaded as explain --json loads it, the same scene either way. Posed and its
/// labels worked out before the answer starts, so a failure is a 422, not a broken 200.
Reply explain_stream(ServedScene& scenes, const Options& o,
                     const std::optional<CopiesListed>& listed) {
  std::shared_ptr<const Scene> scene = scenes.kept_scene(o);
  if (!scene) scene = std::make_shared<const Scene>(load_scene_or_model(o.scene, o));
  auto moment = std::make_shared<const ExplainMoment>(
      explain_moment(*scene, time_for(*scene, o), fps_for(*scene, o)));
  Reply reply{200, "application/json", "", {}, {}};
  reply.stream = [scene, moment, listed](const std::function<void(const std::string&)>& out) {
    write_explain_json(*moment, listed ? &*listed : nullptr, out);
  };
  return reply;
}

Reply explain_reply(ServedScene& scenes, const Options& served, const MomentQuery& q) {
  return answer([&] { return explain_stream(scenes, options_for(served, q), std::nullopt); });
}

/// /api/nodes: /explain.json's nodes with at most q.copies (default 10) of each node's
/// copies (and q.show), each node with copies saying how many it has: what the page's
/// node table shows. A scene of 8 000 copies is 7 MB of /explain.json, and seconds for a
/// browser to lay out as rows; this answer stays small.
Reply nodes_reply(ServedScene& scenes, const Options& served, const MomentQuery& q) {
  return answer([&] {
    const CopiesListed listed{static_cast<std::size_t>(q.copies.value_or(10)), q.show};
    return explain_stream(scenes, options_for(served, q), listed);
  });
}

std::string optional_number(const std::optional<double>& x) {
  return x ? json_number(*x) : "null";
}

/// {"params": [{name, value, min, max, step, label, kind}], "languages", "scene", "fps",
/// "duration", "width", "height", "samples"}: what the page needs for its sliders and command line.
Reply params_reply(const Options& served) {
  return answer([&] {
    const Scene scene = load_scene_or_model(served.scene, served);
    std::string out = "{\"params\": [";
    for (std::size_t i = 0; i < scene.params.size(); ++i) {
      const Param& p = scene.params[i];
      std::string value;
      for (double v : p.value) value += (value.empty() ? "" : ", ") + json_number(v);
      out += std::string(i ? ",\n  " : "\n  ") + "{\"name\": " + json_string(p.name) +
             ", \"value\": " + (p.vector ? "[" + value + "]" : value) +
             ", \"min\": " + optional_number(p.min) + ", \"max\": " + optional_number(p.max) +
             ", \"step\": " + optional_number(p.step) +
             ", \"label\": " + json_string(p.label.empty() ? p.name : p.label) +
             ", \"kind\": " + (p.vector ? "\"vector\"" : "\"number\"") + "}";
    }
    // The languages the labels are written in, first seen first: the page's switch.
    std::vector<std::string> languages;
    for (const Label& label : scene.labels)
      for (const LabelTranslation& tr : label.translations)
        if (std::find(languages.begin(), languages.end(), tr.language) == languages.end())
          languages.push_back(tr.language);
    out += "], \"languages\": [";
    for (std::size_t i = 0; i < languages.size(); ++i)
      out += (i ? ", " : "") + json_string(languages[i]);
    out += "], \"scene\": " + json_string(served.scene) +
           ", \"fps\": " + json_number(fps_for(scene, served)) +
           ", \"duration\": " + json_number(scene.animation.duration) +
           ", \"width\": " + std::to_string(scene.output.width) +
           ", \"height\": " + std::to_string(scene.output.height) +
           ", \"samples\": " + std::to_string(scene.output.samples) + "}\n";
    return Reply{200, "application/json", out, {}, {}};
  });
}

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

/// The files to watch: the scene file and, when it loads, every file it reads; the
/// messages in `problem` when it does not.
std::vector<std::string> files_read(const Options& served, std::string& problem) {
  std::vector<std::string> files{served.scene};
  try {
    const Scene scene = load_scene_for_images(served.scene, served);
    files.insert(files.end(), scene.input_files.begin(), scene.input_files.end());
  } catch (const SceneError& e) {
    problem = lines_of(e.messages);
  }
  return files;
}

/// Reloads the scene after a change on disk and tells the page: `changed` always,
/// then `error` with the messages when it no longer loads.
void on_disk_change(const Options& served, serve::Server& server, serve::FileWatcher& watcher,
                    ServedScene& scenes) {
  scenes.forget();
  std::vector<std::string> files;
  std::string problem;
  try {
    files = files_read(served, problem);
  } catch (const UsageError& e) {
    problem = "quatray: error: " + e.message;
  }
  // Still loadable: watch what it reads now. Broken: keep watching what it read.
  if (problem.empty()) watcher.watch(files);
  server.set_greeting(problem.empty() ? "" : serve::sse_event("error", problem));
  server.broadcast("changed", served.scene);
  if (!problem.empty()) {
    server.broadcast("error", problem);
    std::fprintf(stderr, "%s\n", problem.c_str());
  } else {
    std::fprintf(stderr, "quatray: %s changed\n", served.scene.c_str());
  }
}

}  // namespace

int run_serve(const Options& o) {
  const std::atomic<bool>& interrupted = interrupt_flag();
  // A client that goes away mid-answer makes the next write fail (EPIPE), which the
  // server handles; the default action of SIGPIPE would end the process.
  std::signal(SIGPIPE, SIG_IGN);
  if (!std::filesystem::is_regular_file(o.scene)) throw UsageError{"no scene file " + o.scene};
  std::string problem;  // served anyway: the page shows the messages until fixed
  const std::vector<std::string> files = files_read(o, problem);
  if (!problem.empty()) std::fprintf(stderr, "%s\n", problem.c_str());
  ServedScene scenes(o);
  serve::Server server({[&](const MomentQuery& q, const std::atomic<bool>& cancel) {
                          return render_png(scenes, o, q, cancel);
                        },
                        [&](const MomentQuery& q) { return explain_reply(scenes, o, q); },
                        [&](const MomentQuery& q) { return nodes_reply(scenes, o, q); },
                        [&] { return params_reply(o); },
                        [&](const MomentQuery& q) { return pick_reply(scenes, o, q); }});
  if (!problem.empty()) server.set_greeting(serve::sse_event("error", problem));
  const int port = server.bind(o.host, o.port);
  if (!is_loopback(o.host))
    std::fprintf(stderr,
                 "quatray: warning: listening on %s, not only this machine: anyone who can "
                 "reach it can make it render\n",
                 o.host.c_str());
  const bool v6 = o.host.find(':') != std::string::npos;
  const std::string url =
      "http://" + (v6 ? "[" + o.host + "]" : o.host) + ":" + std::to_string(port) + "/";
  std::printf("%s\n", url.c_str());
  std::fflush(stdout);
  std::fprintf(stderr, "quatray: serving %s at %s (Ctrl-C stops)\n", o.scene.c_str(), url.c_str());
  std::atomic<bool> finished{false};
  std::thread http([&] {
    server.run();
    finished = true;
  });
  {
    serve::FileWatcher watcher([&] { on_disk_change(o, server, watcher, scenes); });
    watcher.watch(files);
    while (!interrupted.load()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  // stop() before the server thread is listening would be lost: repeat until it ends.
  while (!finished) {
    server.stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  http.join();
  std::fprintf(stderr, "quatray: stopped serving\n");
  return kExitOk;
}

}  // namespace quatray
