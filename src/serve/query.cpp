#include "serve/query.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace quatray::serve {

namespace {

std::string quoted(const std::string& text) {
  return "\"" + text + "\"";
}

double number_of(const std::string& key, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(begin, &end);
  // strtod skips leading spaces and reads "inf" and "nan": none of those is a moment.
  if (text.empty() || end != begin + text.size() || text.front() == ' ' || errno == ERANGE)
    throw BadQuery{key + ": not a number: " + quoted(text)};
  if (!std::isfinite(value)) throw BadQuery{key + ": must be a finite number, got " + quoted(text)};
  return value;
}

int count_of(const std::string& key, const std::string& text, int max) {
  const double value = number_of(key, text);
  if (value != std::floor(value)) throw BadQuery{key + ": not a whole number: " + quoted(text)};
  if (value < 1 || value > max)
    throw BadQuery{key + ": " + text + " is not in [1, " + std::to_string(max) + "]"};
  return static_cast<int>(value);
}

}  // namespace

MomentQuery parse_moment_query(const std::multimap<std::string, std::string>& params,
                               QueryFor endpoint) {
  MomentQuery q;
  const bool image = endpoint == QueryFor::Render || endpoint == QueryFor::Pick,
             picks = endpoint == QueryFor::Pick, nodes = endpoint == QueryFor::Nodes;
  for (auto it = params.begin(); it != params.end(); ++it) {
    const std::string& key = it->first;
    const std::string& value = it->second;
    if (params.count(key) > 1) throw BadQuery{"query key " + quoted(key) + " given more than once"};
    if (key == "t") {
      q.t = number_of("t", value);
      if (*q.t < 0) throw BadQuery{"t: must be zero or more, got " + quoted(value)};
    } else if (image && key == "width") {
      q.width = count_of(key, value, kMaxImageSide);
    } else if (image && key == "height") {
      q.height = count_of(key, value, kMaxImageSide);
    } else if (picks && (key == "x" || key == "y")) {
      (key == "x" ? q.x : q.y) = number_of(key, value);
    } else if (!picks && image && key == "samples") {
      q.samples = count_of(key, value, kMaxSamples);
    } else if (nodes && key == "copies") {
      const double copies = number_of(key, value);
      if (copies != std::floor(copies) || copies < 0 || copies > kMaxCopiesListed)
        throw BadQuery{"copies: " + value + " is not a whole number in [0, " +
                       std::to_string(kMaxCopiesListed) + "]"};
      q.copies = static_cast<int>(copies);
    } else if (nodes && key == "show") {
      q.show = value;
    } else if (key == "lang") {
      q.lang = value;
    } else if (key.rfind("set.", 0) == 0) {
      const std::string name = key.substr(4);
      if (name.empty())
        throw BadQuery{"query key \"set.\" names no parameter: write set.NAME=VALUE"};
      q.sets.push_back(name + "=" + value);
    } else {
      const char* known = picks   ? "t, x, y, width, height, "
                          : image ? "t, width, height, samples, "
                          : nodes ? "t, copies, show, "
                                  : "t, ";
      throw BadQuery{"unknown query key " + quoted(key) + " (known: " + known + "lang, set.NAME)"};
    }
  }
  if (picks && !(q.x && q.y)) throw BadQuery{"x and y: the point to pick, in pixels, are needed"};
  return q;
}

}  // namespace quatray::serve
