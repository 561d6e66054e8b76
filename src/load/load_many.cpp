// Reading a node's "scatter" and "instances": many copies of its shape.
#include <cstdio>

#include "load/instances_csv.hpp"
#include "load/loader_context.hpp"
#include "scene/machine.hpp"
#include "scene/scatter.hpp"

namespace quatray::loading {

namespace {

/// The format's bound on a scatter's count.
constexpr long long kMaxScatter = 50'000'000;
/// What one instance costs in all, measured: a million scattered tori peak at 481 MiB
/// (the copy's data, Embree's instance and its share of the top-level BVH).
constexpr double kBytesPerInstance = 480;

/// Empty, or why `count` instances could not fit in this machine's memory.
std::string scatter_memory_problem(double count) {
  const double needed = count * kBytesPerInstance;
  const double spare = spare_memory();
  if (needed <= spare) return "";
  char text[160];
  std::snprintf(text, sizeof text,
                " needs about %.1f GiB for its instances, more than this machine can spare "
                "(%.1f GiB)",
                needed / 1073741824.0, physical_memory() / 1073741824.0);
  return text;
}

std::optional<std::pair<Vec3, Vec3>> read_box(Context& cx, const Phrase& what) {
  std::vector<Vec3> corners;
  bool ok = true;
  const bool is_list = cx.in.sequence(what, [&](std::size_t i) {
    auto v = cx.in.vec3(what.element(i));
    ok = ok && v.has_value();
    if (v) corners.push_back(*v);
  });
  if (!is_list || !ok) return std::nullopt;
  if (corners.size() != 2) {
    cx.diag.error(cx.in.loc(), what + " must be two corners [[x0, y0, z0], [x1, y1, z1]]");
    return std::nullopt;
  }
  return std::make_pair(corners[0], corners[1]);
}

void read_scale_range(Context& cx, ScatterSpec& spec, const Phrase& what) {
  const SourceLoc at = cx.in.loc();
  if (!cx.in.at_sequence()) {
    if (auto s = cx.in.positive(what)) spec.scale_min = spec.scale_max = *s;
    return;
  }
  auto range = cx.in.numbers(what, 2);
  if (!range) return;
  if (!((*range)[0] > 0 && (*range)[1] >= (*range)[0])) {
    cx.diag.error(at, what + " must be [smin, smax] with 0 < smin <= smax");
    return;
  }
  spec.scale_min = (*range)[0], spec.scale_max = (*range)[1];
}

}  // namespace

std::optional<InstanceSet> read_scatter(Context& cx, const Phrase& where) {
  ScatterSpec spec;
  const SourceLoc at = cx.in.loc();
  bool has_count = false, has_within = false;
  const std::size_t errors_before = cx.diag.size();
  const std::vector<std::string> keys = {"count", "seed", "within",     "orientation",
                                         "scale", "spin", "euler_order"};
  const bool ok = cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    const Phrase what = in_quotes(key) + " in " + where;
    if (key == "count") {
      const SourceLoc count_at = cx.in.loc();
      if (auto v = cx.in.number(what)) {
        if (*v < 0 || *v != std::floor(*v))
          cx.diag.error(count_at, what + " must be a whole number of 0 or more");
        else if (*v > kMaxScatter)
          cx.diag.error(count_at, what + " is " + cx_number(*v) + "; the format allows at most " +
                                      cx_number(kMaxScatter));
        else if (const std::string problem = scatter_memory_problem(*v); !problem.empty())
          cx.diag.error(count_at, what + " of " + cx_number(*v) + problem);
        else
          spec.count = static_cast<long long>(*v), has_count = true;
      }
    } else if (key == "seed") {
      if (auto v = cx.in.unsigned64(what)) spec.seed = *v;
    } else if (key == "within") {
      if (auto box = read_box(cx, what))
        spec.low = box->first, spec.high = box->second, has_within = true;
    } else if (key == "orientation") {
      using O = ScatterSpec::Orientation;
      if (auto v = cx.in.choice<O>(
              what, {{"uniform", O::Uniform}, {"fixed", O::Fixed}, {"euler", O::Euler}}))
        spec.orientation = *v;
    } else if (key == "euler_order") {
      if (auto v = cx.in.keyword(what, {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}))
        spec.euler_order = *euler_order_from_name(*v);
    } else if (key == "scale") {
      read_scale_range(cx, spec, what);
    } else if (key == "spin") {
      if (auto v = cx.in.number(what)) spec.spin_degrees_per_second = *v;
    } else {
      cx.in.unknown_key(key, loc, where, keys);
    }
  });
  if (!ok) return std::nullopt;
  if (!has_count && cx.diag.size() == errors_before)
    cx.diag.error(at, where + " needs a \"count\"");
  if (!has_within && cx.diag.size() == errors_before)
    cx.diag.error(at, where + " needs \"within\": [[x0, y0, z0], [x1, y1, z1]]");
  if (cx.diag.size() != errors_before) return std::nullopt;
  return scatter_instances(spec);
}

std::optional<InstanceSet> read_instances(Context& cx, const Phrase& where) {
  std::string file;
  SourceLoc file_loc;
  const SourceLoc at = cx.in.loc();
  const bool ok = cx.in.mapping(where, [&](const std::string& key, SourceLoc loc) {
    if (key == "file") {
      file_loc = cx.in.loc();
      if (auto v = cx.in.string(in_quotes(key) + " in " + where)) file = *v;
    } else {
      cx.in.unknown_key(key, loc, where, {"file"});
    }
  });
  if (!ok) return std::nullopt;
  if (file.empty()) {
    if (file_loc.line == 0) cx.diag.error(at, where + " needs a \"file\" (a .csv)");
    return std::nullopt;
  }
  const auto path = readable_path(cx, file, file_loc, "instances file", where);
  if (!path) return std::nullopt;
  cx.scene.input_files.push_back(*path);
  return read_instances_csv(*path, file_loc, cx.diag);
}

}  // namespace quatray::loading
