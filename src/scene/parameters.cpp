#include "scene/parameters.hpp"

namespace quatray {

expr::Names expression_names(const std::vector<Param>& params) {
  expr::Names names;
  names.add("t");
  names.add("frame");
  names.add("fps");
  for (const Param& p : params)
    if (!p.vector) names.add(p.name);
  return names;
}

std::vector<double> expression_slots(const std::vector<Param>& params, double fps, double time) {
  std::vector<double> slots = {time, time * fps, fps};
  for (const Param& p : params)
    if (!p.vector) slots.push_back(p.value.empty() ? 0.0 : p.value[0]);
  return slots;
}

}  // namespace quatray
