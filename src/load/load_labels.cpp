// Reading `labels`: text drawn over the image. The markup and the font are checked
// later, by the overlay stage that knows Pango; here only the keys and their types.
#include "load/loader_context.hpp"
#include "scene/node_report.hpp"

namespace quatray::loading {

namespace {

/// A point in pixels whose components may be expressions of t (their indices to `e`).
std::optional<glm::dvec2> read_point(Context& cx, const std::string& what, const std::string& key,
                                     std::array<int, 2>& e) {
  TimeCapture times{key, true, 0, {}};
  auto v = cx.in.timed(&times, [&] { return cx.in.numbers(what, 2); });
  if (!v) return std::nullopt;
  e = {times.expression_at(0), times.expression_at(1)};
  return glm::dvec2((*v)[0], (*v)[1]);
}

/// `text` as a map from language code to text; the language is chosen once the whole
/// scene is read (its `output.lang` may come later).
void read_translations(Context& cx, Label& label, const std::string& what) {
  label.translations_loc = cx.in.loc();
  int entries = 0;
  cx.in.mapping(what, [&](const std::string& language, SourceLoc loc) {
    ++entries;
    if (!is_language_code(language))
      cx.diag.error(loc, "language " + in_quotes(language) + " in " + what +
                             " is not a language code (" + kLanguageCodeForm + ")");
    const SourceLoc text_loc = cx.in.loc();
    if (auto v = cx.in.string(in_quotes(language) + " of " + what))
      label.translations.push_back({language, *v, text_loc});
  });
  if (entries == 0) cx.diag.error(label.translations_loc, what + " has no language in it");
}

void read_label(Context& cx, std::size_t index) {
  Label label;
  label.loc = cx.in.loc();
  const std::string where = "labels[" + std::to_string(index) + "]";
  bool has_text = false, has_at = false, has_anchor = false;
  SourceLoc at_loc;
  const std::vector<std::string> keys = {"text",  "at",   "anchor", "size",
                                         "color", "font", "offset", "align"};
  const bool ok = cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const std::string what = in_quotes(key) + " in " + where;
    if (key == "text") {
      label.text_loc = cx.in.loc();
      has_text = true;  // given, even when bad: one error, not two
      if (cx.in.at_mapping())
        read_translations(cx, label, what);
      else if (auto v = cx.in.string(what))
        label.text = *v;
    } else if (key == "at") {
      at_loc = loc, has_at = true;  // even when bad: one error, not two
      if (auto v = read_point(cx, what, where + ".at", label.at_expr)) label.at = *v;
    } else if (key == "anchor") {
      label.anchor_loc = cx.in.loc(), has_anchor = true;  // even when bad
      if (auto v = cx.in.string(what)) label.anchor = *v;
    } else if (key == "size") {
      const SourceLoc at = cx.in.loc();
      if (auto v = read_timed_number(cx, what, where + ".size", label.size_expr)) {
        if (label.size_expr < 0 && !(*v > 0))
          cx.diag.error(at, what + " must be greater than 0, got " + cx_number(*v));
        else
          label.size = *v;
      }
    } else if (key == "color") {
      if (auto v = cx.in.color(what)) label.color = *v;
    } else if (key == "font") {
      label.font_loc = cx.in.loc();
      if (auto v = cx.in.string(what)) label.font = *v;
    } else if (key == "offset") {
      if (auto v = read_point(cx, what, where + ".offset", label.offset_expr)) label.offset = *v;
    } else if (key == "align") {
      if (auto v = cx.in.choice<LabelAlign>(what, {{"left", LabelAlign::Left},
                                                   {"center", LabelAlign::Center},
                                                   {"right", LabelAlign::Right}}))
        label.align = *v;
    } else {
      cx.in.unknown_key(key, loc, where, keys);
    }
  });
  if (!ok) return;
  if (!has_text) cx.diag.error(label.loc, where + " has no " + in_quotes("text"));
  if (has_at && !label.anchor.empty())
    cx.diag.error(at_loc, where + " has both " + in_quotes("at") + " and " + in_quotes("anchor") +
                              " (give one)");
  if (!has_at && !has_anchor && has_text)
    cx.diag.error(label.loc, where + " needs " + in_quotes("at") + " (a pixel position) or " +
                                 in_quotes("anchor") + " (a node name)");
  cx.scene.labels.push_back(std::move(label));
}

}  // namespace

void read_labels(Context& cx) {
  cx.scene.labels.clear();
  cx.in.sequence("labels", [&](std::size_t i) { read_label(cx, i); });
}

namespace {

std::string language_list(const Label& label) {
  std::string list;
  for (const LabelTranslation& t : label.translations)
    list += (list.empty() ? "" : ", ") + in_quotes(t.language);
  return list;
}

/// The language's text of a label written as a map, or false (reported) when it has none.
bool choose_language(Context& cx, Label& label, const std::string& language,
                     const std::string& where) {
  if (label.translations.empty()) return true;
  const LabelTranslation* chosen = language.empty() ? &label.translations.front() : nullptr;
  for (const LabelTranslation& t : label.translations)
    if (!chosen && t.language == language) chosen = &t;
  if (!chosen) {
    cx.diag.error(label.translations_loc, where + " has no text in the language " +
                                              in_quotes(language) + " (it has " +
                                              language_list(label) + ")");
    return false;
  }
  label.text = chosen->text;
  label.text_loc = chosen->loc;
  return true;
}

}  // namespace

NodeNames::NodeNames(const Scene& scene) : scene_(scene) {
  for (std::size_t i = 0; i < scene.nodes.size(); ++i)
    index_.emplace(scene.nodes[i].name, static_cast<int>(i));
}

std::optional<NodeRef> NodeNames::operator()(const std::string& name) const {
  if (const auto found = index_.find(name); found != index_.end()) return NodeRef{found->second};
  const std::optional<CopyName> copy = parse_copy_name(name);
  if (!copy) return {};
  const auto node = index_.find(copy->node);
  if (node == index_.end() || scene_.nodes[node->second].instance_set < 0) return {};
  const InstanceSet& set = scene_.instance_sets[scene_.nodes[node->second].instance_set];
  if (copy->copy >= set.size()) return {};
  const long k = static_cast<long>(copy->copy);
  return NodeRef{node->second, k};
}

std::string NodeNames::hint(const std::string& name) const {
  const std::size_t open = name.rfind('[');
  const auto node = open == std::string::npos ? index_.end() : index_.find(name.substr(0, open));
  if (node != index_.end()) {
    const Node& n = scene_.nodes[node->second];
    if (n.instance_set < 0) return " (" + in_quotes(n.name) + " has no copies)";
    const std::size_t count = scene_.instance_sets[n.instance_set].size();
    return " (" + in_quotes(n.name) + " has " + std::to_string(count) + " copies, " + n.name +
           "[0] to " + n.name + "[" + std::to_string(count - 1) + "])";
  }
  std::vector<std::string> all;
  for (const Node& n : scene_.nodes) all.push_back(n.name);
  return did_you_mean(name, all);
}

void finish_labels(Context& cx, const std::string& language) {
  Scene& scene = cx.scene;
  if (scene.labels.empty()) return;
  const std::string chosen = language.empty() ? scene.output.lang : language;
  const expr::Names names = expression_names(scene.params);
  const NodeNames nodes(scene);
  for (std::size_t i = 0; i < scene.labels.size(); ++i) {
    Label& label = scene.labels[i];
    const std::string where = "labels[" + std::to_string(i) + "]";
    if (!choose_language(cx, label, chosen, where)) continue;
    try {
      label.text_template = parse_label_template(label.text, names, std::cref(nodes));
    } catch (const LabelTemplateError& e) {
      std::string hint = e.hint.empty() ? "" : " (" + e.hint + ")";
      if (!e.unknown_node.empty()) hint = nodes.hint(e.unknown_node);
      if (const std::string guess = did_you_mean(e.unknown_name, names.all());
          !e.unknown_name.empty() && !guess.empty())
        hint = guess;
      for (const Param& p : scene.params)
        if (p.vector && p.name == e.unknown_name)
          hint = " (" + vector_parameter_problem(p.name) + ")";
      cx.diag.error(label.text_loc,
                    e.what() + (" in " + in_quotes("text") + " of " + where) + hint);
    }
  }
}

}  // namespace quatray::loading
