#pragma once
#include "scene/diagnostics.hpp"
#include "scene/loader.hpp"
#include "scene/pose.hpp"
#include "test_support.hpp"

namespace quatray::test {

inline Scene load(const std::string& yaml) {
  return load_scene_text(yaml, "test.yaml");
}

/// The messages a bad scene gives (empty if it loads).
inline std::vector<std::string> errors_of(const std::string& yaml) {
  try {
    load(yaml);
  } catch (const SceneError& e) {
    return e.messages;
  }
  return {};
}

inline const Node& node_named(const Scene& s, const std::string& name) {
  for (const auto& n : s.nodes)
    if (n.name == name) return n;
  FAIL("no node " << name);
  return s.nodes.front();
}

inline int index_named(const Scene& s, const std::string& name) {
  return static_cast<int>(&node_named(s, name) - s.nodes.data());
}

}  // namespace quatray::test
