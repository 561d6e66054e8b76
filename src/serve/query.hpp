#pragma once
// The queries of `serve`'s two scene endpoints, read from a URL's decoded parameters:
// /render.png?t=T&width=W&height=H&samples=N&set.NAME=VALUE...,
// /explain.json?t=T&set.NAME=VALUE..., /api/nodes?t=T&copies=K&show=NAME[k]&set... (explain's
// nodes with at most K copies of each node, and copy NAME[k]) and
// /api/pick?t=T&x=X&y=Y&width=W&height=H&set... (the node under image point (X, Y) of that
// picture). Only the form is checked here (known keys,
// each once, numbers that parse and lie in the command line's ranges); whether a parameter exists
// and takes that value is the loader's question, as for --set.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace quatray::serve {

/// A query that cannot be answered: 400, with the message.
struct BadQuery {
  std::string message;
};

/// Which endpoint a query is for: explain takes no image sizes, nodes takes explain's
/// keys and how many copies to list, pick takes a point and sizes but no samples.
enum class QueryFor { Render, Explain, Nodes, Pick };

/// The moment, image and parameters a query asks for; unset: the spec's defaults.
struct MomentQuery {
  std::optional<double> t;           ///< seconds, finite, >= 0
  std::optional<int> width, height;  ///< pixels, 1 to kMaxImageSide
  std::optional<int> samples;        ///< 1 to kMaxSamples
  std::vector<std::string> sets;     ///< "NAME=VALUE" for each set.NAME, by name
  std::string lang;                  ///< lang=CODE; empty: the scene's default
  std::optional<double> x, y;        ///< pick: the image point, in pixels (both required)
  std::optional<int> copies;  ///< nodes: the copies of each node to list, 0 to kMaxCopiesListed
  std::string show;           ///< nodes: a copy "NAME[k]" to list beyond those
};

/// The limits `render`'s --width, --height and --samples apply.
constexpr int kMaxImageSide = 32768;
constexpr int kMaxSamples = 65536;
/// /api/nodes lists at most this many copies of a node (the page asks for a few).
constexpr int kMaxCopiesListed = 1000;

/// Reads decoded query parameters (key → value, a key possibly repeated). Throws BadQuery
/// for an unknown key, a key given twice, an empty parameter name, a number that does not
/// parse or lies outside its range, and a pick without x and y.
MomentQuery parse_moment_query(const std::multimap<std::string, std::string>& params,
                               QueryFor endpoint);

}  // namespace quatray::serve
