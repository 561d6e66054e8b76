// quatray explain: every node's rotation, locally and in the world, in the three
// forms a lecturer checks on a slide, then each label's text at that moment. Two fixed
// layouts, so scripts can read it: text (six decimals) and, with --json, one JSON
// object holding every number in full.
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "app/explain_json.hpp"
#include "app/json_text.hpp"
#include "cli/commands.hpp"
#include "cli/render_setup.hpp"
#include "scene/diagnostics.hpp"
#include "scene/node_report.hpp"

namespace quatray {

namespace {

// The text layout.

std::string number(double x) {
  if (std::abs(x) < 5e-7) x = 0.0;  // never print -0.000000
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", x);
  return buf;
}

template <typename... T>
std::string list(T... values) {
  std::string out = "[";
  for (double v : {static_cast<double>(values)...}) out += (out.size() > 1 ? ", " : "") + number(v);
  return out + "]";
}

void print_rotation(const char* frame, const RotationReport& r) {
  const Quat& q = r.q;
  const Mat3& m = r.matrix;
  std::printf("  %s q = %s\n", frame, list(q.w, q.x, q.y, q.z).c_str());
  std::printf("  %s axis = %s angle = %s\n", frame, list(r.axis.x, r.axis.y, r.axis.z).c_str(),
              number(r.degrees).c_str());
  std::printf("  %s matrix = [%s, %s, %s]\n", frame, list(m[0][0], m[1][0], m[2][0]).c_str(),
              list(m[0][1], m[1][1], m[2][1]).c_str(), list(m[0][2], m[1][2], m[2][2]).c_str());
}

void print_text(const NodeReport& r) {
  std::printf("%s\n", r.name.c_str());
  print_rotation("local", r.local);
  print_rotation("world", r.world);
  std::printf("  world position = %s\n", list(r.position.x, r.position.y, r.position.z).c_str());
}

}  // namespace

int run_explain(const Options& o) {
  const Scene scene = load_scene_or_model(o.scene, o);
  // Label values first: one that is not finite is an error before anything is printed.
  const ExplainMoment m = explain_moment(scene, time_for(scene, o), fps_for(scene, o));
  if (o.json) {
    write_explain_json(m, nullptr,
                       [](const std::string& piece) { std::fputs(piece.c_str(), stdout); });
    return kExitOk;
  }
  for_each_report(scene, m.posed, m.t, print_text);
  for (std::size_t k = 0; k < m.texts.size(); ++k)
    std::printf("labels[%zu] = %s\n", k, json_string(m.texts[k]).c_str());
  return kExitOk;
}

}  // namespace quatray
