#include "app/explain_json.hpp"

#include <vector>

#include "app/json_text.hpp"
#include "scene/label_text.hpp"
#include "scene/node_report.hpp"

namespace quatray {

namespace {

template <typename... T>
std::string json_list(T... values) {
  std::string out = "[";
  for (double v : {static_cast<double>(values)...})
    out += (out.size() > 1 ? ", " : "") + json_number(v);
  return out + "]";
}

/// {"q": .., "axis": .., "angle": .., "matrix": [rows]}, without the closing brace.
std::string json_rotation(const RotationReport& r) {
  const Quat& q = r.q;
  const Mat3& m = r.matrix;
  return "{\"q\": " + json_list(q.w, q.x, q.y, q.z) +
         ", \"axis\": " + json_list(r.axis.x, r.axis.y, r.axis.z) +
         ", \"angle\": " + json_number(r.degrees) + ", \"matrix\": [" +
         json_list(m[0][0], m[1][0], m[2][0]) + ", " + json_list(m[0][1], m[1][1], m[2][1]) + ", " +
         json_list(m[0][2], m[1][2], m[2][2]) + "]";
}

std::string json_node(const NodeReport& r) {
  return "{\"name\": " + json_string(r.name) + ", \"local\": " + json_rotation(r.local) +
         "}, \"world\": " + json_rotation(r.world) +
         ", \"position\": " + json_list(r.position.x, r.position.y, r.position.z) + "}}";
}

}  // namespace

void write_explain_json(const Scene& scene, double t, double fps,
                        const std::function<void(const std::string&)>& out) {
  const std::vector<PosedNode> posed = pose(scene, t);
  const std::vector<std::string> texts = label_texts(scene, posed, t, fps);
  // One node a line: a scene of many copies prints as it goes, never whole in memory.
  out("{\"time\": " + json_number(t) + ", \"nodes\": [");
  bool first = true;
  for_each_report(scene, posed, t, [&](const NodeReport& r) {
    out((first ? "\n  " : ",\n  ") + json_node(r));
    first = false;
  });
  out(std::string(first ? "" : "\n") + "], \"labels\": [");
  for (std::size_t k = 0; k < texts.size(); ++k)
    out(std::string(k ? "," : "") + "\n  {\"index\": " + std::to_string(k) +
        ", \"text\": " + json_string(texts[k]) + "}");
  out(std::string(texts.empty() ? "" : "\n") + "]}\n");
}

}  // namespace quatray
