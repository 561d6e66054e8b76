#pragma once
#include "scene/diagnostics.hpp"
#include "load/loader.hpp"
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

/// The first message a bad scene gives (the scene must fail to load).
inline std::string first_error(const std::string& yaml) {
  const auto errors = errors_of(yaml);
  REQUIRE_FALSE(errors.empty());
  return errors.front();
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
