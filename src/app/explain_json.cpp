#include "app/explain_json.hpp"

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

ExplainMoment explain_moment(const Scene& scene, double t, double fps) {
  ExplainMoment m;
  m.scene = &scene;
  m.t = t;
  m.posed = pose(scene, t);
  m.texts = label_texts(scene, m.posed, t, fps);
  return m;
}

void write_explain_json(const ExplainMoment& m, const CopiesListed* listed,
                        const std::function<void(const std::string&)>& out) {
  const Scene& scene = *m.scene;
  const std::optional<CopyName> also_copy = listed ? parse_copy_name(listed->also) : std::nullopt;
  // One node a line: a scene of many copies prints as it goes, never whole in memory.
  out("{\"time\": " + json_number(m.t) + ", \"nodes\": [");
  bool first = true;
  const auto write = [&](const std::string& node) {
    out((first ? "\n  " : ",\n  ") + node);
    first = false;
  };
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const int node = static_cast<int>(i);
    const int set = scene.nodes[i].instance_set;
    const std::size_t copies = set < 0 ? 0 : scene.instance_sets[set].size();
    std::string text = json_node(node_report(scene, m.posed, node));
    if (listed && set >= 0) text.insert(text.size() - 1, ", \"copies\": " + std::to_string(copies));
    write(text);
    const std::size_t also = also_copy && also_copy->node == scene.nodes[i].name
                                 ? also_copy->copy
                                 : std::numeric_limits<std::size_t>::max();
    for (std::size_t k = 0; k < copies; ++k)
      if (!listed || k < listed->first || k == also)
        write(json_node(copy_report(scene, m.posed, node, k, m.t)));
  }
  out(std::string(first ? "" : "\n") + "], \"labels\": [");
  for (std::size_t k = 0; k < m.texts.size(); ++k)
    out(std::string(k ? "," : "") + "\n  {\"index\": " + std::to_string(k) +
        ", \"text\": " + json_string(m.texts[k]) + "}");
  out(std::string(m.texts.empty() ? "" : "\n") + "]}\n");
}

void write_explain_json(const Scene& scene, double t, double fps,
                        const std::function<void(const std::string&)>& out) {
  write_explain_json(explain_moment(scene, t, fps), nullptr, out);
}

}  // namespace quatray
