// A scene's parameters: read before the rest of the file (an expression may use a name
// declared below it), then changed by --set NAME=VALUE.
#include "load/load_params.hpp"

#include <cmath>
#include <unordered_map>

#include "load/value_reader.hpp"

namespace quatray::loading {

namespace {

/// A number, or a list of numbers; `vector` tells which was written.
std::optional<std::vector<double>> read_param_value(ValueReader& in, const Phrase& what,
                                                    bool& vector) {
  vector = in.at_sequence();
  if (vector) {
    const SourceLoc at = in.loc();
    auto v = in.numbers(what, 0);
    if (v && v->empty()) {
      in.diag().error(at, what + " must hold at least one number");
      return std::nullopt;
    }
    return v;
  }
  if (auto v = in.number(what)) return std::vector<double>{*v};
  return std::nullopt;
}

std::string range_text(const Param& p) {
  if (p.min && p.max) return "from " + cx_number(*p.min) + " to " + cx_number(*p.max);
  if (p.min) return "at least " + cx_number(*p.min);
  return "at most " + cx_number(*p.max);
}

/// Empty, or why `value` is outside the parameter's range.
std::string range_problem(const Param& p, const std::vector<double>& value) {
  for (double v : value)
    if ((p.min && v < *p.min) || (p.max && v > *p.max))
      return "must be " + range_text(p) + ", got " + cx_number(v);
  return "";
}

void read_param_details(ValueReader& in, Param& p, SourceLoc& value_loc) {
  const Phrase where = "parameter " + in_quotes(p.name);
  bool has_value = false;
  in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const Phrase what = in_quotes(key) + " of " + where;
    if (key == "value") {
      value_loc = in.loc();
      if (auto v = read_param_value(in, what, p.vector)) p.value = *v;
      has_value = true;  // even when bad: one error, not two
    } else if (key == "min") {
      p.min = in.number(what);
    } else if (key == "max") {
      p.max = in.number(what);
    } else if (key == "step") {
      p.step = in.positive(what);
    } else if (key == "label") {
      if (auto s = in.string(what)) p.label = *s;
    } else {
      in.unknown_key(key, loc, where, {"value", "min", "max", "step", "label"});
    }
  });
  if (!has_value) in.diag().error(p.loc, where + " needs a " + in_quotes("value"));
}

void read_param(ValueReader& in, std::vector<Param>& params, const std::string& name,
                SourceLoc name_loc) {
  Param p;
  p.name = name;
  p.loc = name_loc;
  if (!is_parameter_name(name)) {
    in.diag().error(name_loc, "parameter name " + in_quotes(name) +
                                  " must be a letter or _ followed by letters, digits or _");
  } else if (name == "t" || name == "frame" || name == "fps" || name == "pi" ||
             expr::is_function_name(name)) {
    in.diag().error(name_loc, "parameter name " + in_quotes(name) +
                                  " is taken: t, frame, fps, pi and the functions are "
                                  "names every expression has");
  }
  SourceLoc value_loc = in.loc();
  if (in.at_mapping()) {
    read_param_details(in, p, value_loc);
  } else if (auto v = read_param_value(in, "parameter " + in_quotes(name), p.vector)) {
    p.value = *v;
  }
  if (p.min && p.max && *p.min > *p.max)
    in.diag().error(name_loc, "parameter " + in_quotes(name) + " has min " + cx_number(*p.min) +
                                  " above max " + cx_number(*p.max));
  else if (const std::string problem = range_problem(p, p.value); !problem.empty())
    in.diag().error(value_loc, "parameter " + in_quotes(name) + " " + problem);
  if (!p.value.empty()) params.push_back(std::move(p));
}

void read_fps(ValueReader& in, Preamble& preamble) {
  if (!in.at_mapping()) return in.skip();  // reported by the main pass
  in.mapping("animation", [&](const std::string& key, SourceLoc) {
    const YamlEvent& e = in.peek();
    if (key == "fps" && e.kind == YamlEventKind::Scalar && !e.value.empty() &&
        (!e.quoted || e.value[0] == '=' || e.value[0] == '$')) {
      preamble.fps_text = e.value;
      preamble.fps_loc = e.loc;
    }
    in.skip();
  });
}

void read_includes(ValueReader& in, Preamble& preamble) {
  const Phrase what = in_quotes("include");
  auto one = [&] {
    const SourceLoc at = in.loc();
    if (auto s = in.string(what + " entry")) preamble.includes.push_back({*s, at});
  };
  if (in.at_sequence())
    in.sequence(what, [&](std::size_t) { one(); });
  else
    one();
}

}  // namespace

void merge_params(std::vector<Param>& params, const std::vector<Param>& later) {
  // Indexed by name: a file may declare tens of thousands, and a scan per one was
  // quadratic (80 000 took 35 s).
  std::unordered_map<std::string, std::size_t> index;
  index.reserve(params.size() + later.size());
  for (std::size_t i = 0; i < params.size(); ++i) index.emplace(params[i].name, i);
  for (const Param& p : later) {
    const auto [at, added] = index.emplace(p.name, params.size());
    if (added)
      params.push_back(p);
    else
      params[at->second] = p;
  }
}

std::optional<double> written_fps(const Preamble& preamble, const std::vector<Param>& params,
                                  Diagnostics& diag) {
  if (!preamble.fps_text) return std::nullopt;
  const std::string& text = *preamble.fps_text;
  double fps = 0;
  if (text[0] == '=' || text[0] == '$') {
    // $NAME is a number parameter's value, which is also what the expression NAME gives.
    try {
      const auto program =
          expr::Expression::compile(std::string_view(text).substr(1), expression_names(params));
      if (program.uses(kSlotFps)) {
        if (text[0] == '=')
          diag.error(preamble.fps_loc, "the expression " + in_quotes(text) + " of " +
                                           in_quotes("fps") +
                                           " in animation uses fps, which it sets");
        return std::nullopt;
      }
      fps = program.evaluate(expression_slots(params, 0, 0).data());
    } catch (const expr::ExpressionError&) {
      return std::nullopt;  // the main pass reports it
    }
  } else if (!parse_number(text, fps)) {
    return std::nullopt;
  }
  if (!(fps > 0 && std::isfinite(fps))) return std::nullopt;
  return fps;
}

Preamble read_preamble(const std::string& text, Diagnostics& diag) {
  Preamble preamble;
  if (text.find("params") == std::string::npos && text.find("fps") == std::string::npos &&
      text.find("include") == std::string::npos)
    return preamble;
  Diagnostics own(diag.file());
  YamlEvents events(text, own);
  ValueReader in(events, own);
  if (in.at_mapping()) {
    in.mapping("the scene", [&](const std::string& key, SourceLoc) {
      if (key == "params" && in.at_mapping()) {
        in.mapping(in_quotes("params"), [&](const std::string& name, SourceLoc loc) {
          read_param(in, preamble.params, name, loc);
        });
      } else if (key == "params") {
        in.wrong_type(in_quotes("params"), "a mapping of names to values");
      } else if (key == "include") {
        read_includes(in, preamble);
      } else if (key == "animation") {
        read_fps(in, preamble);
      } else {
        in.skip();
      }
    });
  }
  // A syntax error is the main pass's to report; any other message is about params.
  if (!events.failed()) diag.take(std::move(own));
  return preamble;
}

namespace {

/// VALUE of --set NAME=VALUE: a YAML number or flow list of numbers.
std::optional<std::vector<double>> parse_set_value(const std::string& text, bool& vector) {
  Diagnostics quiet("--set");
  YamlEvents events(text, quiet);
  ValueReader in(events, quiet);
  auto v = read_param_value(in, "value", vector);
  if (!quiet.empty() || in.peek().kind != YamlEventKind::End) return std::nullopt;
  return v;
}

std::string kind_of(bool vector, std::size_t size) {
  if (!vector) return "a number";
  return "a list of " + std::to_string(size) + (size == 1 ? " number" : " numbers");
}

}  // namespace

void apply_sets(std::vector<Param>& params, const std::vector<std::string>& sets) {
  for (const std::string& set : sets) {
    const std::size_t eq = set.find('=');
    const std::string option = "--set " + set;
    if (eq == std::string::npos || eq == 0) throw UsageError{option + ": write --set NAME=VALUE"};
    const std::string name = set.substr(0, eq), text = set.substr(eq + 1);
    Param* param = nullptr;
    std::vector<std::string> names;
    for (Param& p : params) {
      names.push_back(p.name);
      if (p.name == name) param = &p;
    }
    if (!param)
      throw UsageError{option + ": the scene has no parameter " + in_quotes(name) +
                       did_you_mean(name, names)};
    bool vector = false;
    const auto value = parse_set_value(text, vector);
    if (!value)
      throw UsageError{option + ": " + in_quotes(text) + " is not a number or a list of numbers"};
    if (vector != param->vector || value->size() != param->value.size())
      throw UsageError{option + ": parameter " + in_quotes(name) + " is " +
                       kind_of(param->vector, param->value.size()) + ", got " +
                       kind_of(vector, value->size())};
    if (const std::string problem = range_problem(*param, *value); !problem.empty())
      throw UsageError{option + ": parameter " + in_quotes(name) + " " + problem};
    param->value = *value;
  }
}

}  // namespace quatray::loading
