#include "scene/diagnostics.hpp"

#include <algorithm>
#include <cctype>

#include "scene/located.hpp"

namespace quatray {

Phrase Phrase::element(std::size_t i) const {
  // The subject ends where what qualifies it begins: the first " in " or " of " outside
  // quotes (a quoted key or name may hold those words). A node's name is still to be
  // filled in here, so it is never searched.
  std::size_t at = text_.size();
  bool quoted = false;
  for (std::size_t c = 0; c < text_.size(); ++c) {
    if (text_[c] == '"') quoted = !quoted;
    if (!quoted && (text_.compare(c, 4, " in ") == 0 || text_.compare(c, 4, " of ") == 0)) {
      at = c;
      break;
    }
  }
  Phrase p = *this;
  const std::string index = "[" + std::to_string(i) + "]";
  p.text_.insert(at, index);
  // A name just where the index goes is the subject's own ("node " + the name): it stays
  // before the index.
  if (p.name_at_ != std::string::npos && p.name_at_ > at) p.name_at_ += index.size();
  return p;
}

void Diagnostics::error(SourceLoc loc, Phrase message) {
  if (stopped_) return;
  errors_.push_back({loc, std::move(message.text_), {}, {}, {}, {}, message.name_at_});
}

void Diagnostics::error_with_note(SourceLoc loc, std::string message, SourceLoc note_loc,
                                  std::string note) {
  if (stopped_) return;
  errors_.push_back({loc, std::move(message), note_loc, std::move(note), {}, {}});
}

void Diagnostics::error_in(SourceLoc scene_loc, std::string file, SourceLoc loc,
                           std::string message) {
  if (stopped_) return;
  errors_.push_back({scene_loc, std::move(message), {}, {}, std::move(file), loc});
}

void Diagnostics::error_in_file(SourceLoc scene_loc, std::string file, std::string message,
                                std::string note) {
  if (stopped_) return;
  errors_.push_back(
      {scene_loc, std::move(message), scene_loc, std::move(note), std::move(file), SourceLoc{}});
}

void Diagnostics::drop_from(SourceLoc from) {
  const auto cut_short = [&](const Diagnostic& d) {
    return d.loc.line > from.line || (d.loc.line == from.line && d.loc.column >= from.column);
  };
  errors_.erase(std::remove_if(errors_.begin(), errors_.end(), cut_short), errors_.end());
}

void Diagnostics::name_node(std::size_t from, const std::string& label) {
  // A node's children are read within it, and named first: what is left names it.
  for (std::size_t i = from; i < errors_.size(); ++i) {
    Diagnostic& d = errors_[i];
    if (d.name_at == std::string::npos) continue;
    d.message.insert(d.name_at, label);
    d.name_at = std::string::npos;
  }
}

std::string located(const std::string& file, SourceLoc loc, const char* kind,
                    const std::string& text) {
  if (loc.line == 0) return file + ": " + kind + ": " + text;  // a file without lines to name
  return file + ":" + std::to_string(loc.line) + ":" + std::to_string(loc.column) + ": " + kind +
         ": " + text;
}

std::vector<std::string> Diagnostics::formatted() const {
  std::vector<const Diagnostic*> sorted;
  for (const auto& d : errors_) sorted.push_back(&d);
  std::stable_sort(sorted.begin(), sorted.end(), [](const Diagnostic* a, const Diagnostic* b) {
    if (a->loc.line != b->loc.line) return a->loc.line < b->loc.line;
    return a->loc.column < b->loc.column;
  });
  std::vector<std::string> lines;
  for (const Diagnostic* d : sorted) {
    if (!d->other_file.empty())
      lines.push_back(located(d->other_file, d->other_loc, "error", d->message));
    else
      lines.push_back(located(file_, d->loc, "error", d->message));
    if (!d->note.empty()) lines.push_back(located(file_, d->note_loc, "note", d->note));
  }
  return lines;
}

namespace {
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}
std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
}  // namespace

std::string in_quotes(const std::string& s) {
  return "\"" + s + "\"";
}

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  // The same word in another case first (PI for pi), then the fewest edits, then the
  // candidate the word begins like (quat for quaternion, childs for children): authors
  // shorten and pluralise names more often than they mistype them.
  const std::string lower_word = lowercase(word);
  for (const auto& c : candidates)
    if (lowercase(c) == lower_word) return c;
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(lower_word, lowercase(c));
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  if (!best.empty()) return best;
  std::size_t best_prefix = 3;
  for (const auto& c : candidates) {
    const std::string lower = lowercase(c);
    std::size_t p = 0;
    while (p < lower.size() && p < lower_word.size() && lower[p] == lower_word[p]) ++p;
    if (p > best_prefix && 2 * p >= word.size()) {
      best = c;
      best_prefix = p;
    }
  }
  return best;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string guess = closest_match(word, candidates);
  return guess.empty() ? "" : " (did you mean " + in_quotes(guess) + "?)";
}

// A quick look's positions are in the scene made around the model, not in a file of the
// user's: its messages name the model alone.
SceneError scene_error_at(const Scene& scene, SourceLoc loc, const std::string& message) {
  return SceneError{
      {located(scene.source_path, scene.quick_look ? SourceLoc{} : loc, "error", message)}};
}

std::string scene_warning_at(const Scene& scene, SourceLoc loc, const std::string& message) {
  return located(scene.source_path, scene.quick_look ? SourceLoc{} : loc, "warning", message);
}

void Diagnostics::take(Diagnostics&& other) {
  if (stopped_) return other.errors_.clear();
  for (Diagnostic& d : other.errors_) errors_.push_back(std::move(d));
  other.errors_.clear();
}

}  // namespace quatray
