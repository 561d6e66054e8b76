// Benchmark: quatray against the floor a bare Embree loop sets, at growing N.
// Not a test: it prints figures. Each run is a process of its own, so the peak
// memory reported is that run's.
//
//   quatray_bench                    N = 1, 1 000, 100 000, 1 000 000 (scatter)
//   quatray_bench 1000 100000        chosen N
//   quatray_bench --load N           a file of N nodes written node by node: load time, memory,
//                                    and libyaml alone reading the same file
//   quatray_bench --animate N F      F frames of N spinning tori through `quatray animate`
//   quatray_bench --scene N FILE     write the scene of N tori (scatter) as YAML
//   quatray_bench --instances N DIR  the same instances as CSV, with a quatray scene using it and
//                                    POV-Ray scenes (native torus, mesh2) of the same picture
//   quatray_bench --one N            one N, one line (what the driver runs)
//   quatray_bench --moment SCENE...  the time to evaluate each scene at a moment (expressions,
//                                    keys, camera, lights, labels: per-frame work before tracing)
//   quatray_bench --skinning N       ms a frame to skin N vertices of 4 influences, each method
//   quatray_bench --model FILE [F]   a skinned model's animation, F frames (default 60) at
//                                    1280x720, 1 spp: pose, skin + refit, trace ms and frames/s
//   quatray_bench --scaling          each stage's time and the peak memory as N grows by 10x,
//                                    as the pixels grow by 4x, and on 1 and 2 threads; the
//                                    stages add up to the process's wall time
//   quatray_bench --stages N W H T   one row of it (T threads, 0: all)
//   quatray_bench --labels SCENE...  filling in the scenes' label values at a moment
//
// Frame times are the best of three runs (quatray and the bare loop alternating).
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <thread>

#include <tbb/global_control.h>
#include <vector>

#include <yaml.h>

#include "bare_loop.hpp"
#include "bench_scene.hpp"
#include "image/image_file.hpp"
#include "label_bench.hpp"
#include "load/loader.hpp"
#include "model_bench.hpp"
#include "moment_bench.hpp"
#include "scene/pose.hpp"
#include "skinning_bench.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double peak_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

constexpr int kRepeats = 3;

/// The benchmark scene of `count` tori, written to a file and loaded from it as a user's
/// would be; `seconds` is how long loading took.
quatray::Scene load_scatter(long count, double& seconds) {
  const std::string path =
      quatray::bench::temporary_file("scatter", quatray::bench::scatter_scene(count));
  const auto t = Clock::now();
  quatray::Scene scene = quatray::load_scene(path);
  seconds = since(t);
  std::filesystem::remove(path);
  return scene;
}

int run_one(long count) {
  double load = 0;
  const quatray::Scene scene = load_scatter(count, load);
  quatray::Device device;
  quatray::InstancedScene instances(device, scene);
  quatray::RenderSettings s{1280, 720, 4, 0, false, 0};
  // Best of a few runs, alternating quatray and the bare loop, so that both see the
  // same noise of this shared machine and neither pays alone for warming up.
  quatray::RenderStats stats;
  quatray::bench::BareTimes bare;
  for (int run = 0; run < kRepeats; ++run) {
    quatray::RenderStats this_run;
    quatray::render(scene, instances, s, this_run);
    if (run == 0 || this_run.seconds < stats.seconds) stats = this_run;
    const quatray::bench::BareTimes b = quatray::bench::bare_frame(scene, instances, s);
    if (run == 0) bare = b;
    bare.single_seconds = std::min(bare.single_seconds, b.single_seconds);
    bare.packet_seconds = std::min(bare.packet_seconds, b.packet_seconds);
  }
  std::printf("%9ld %7.3f %7.3f %7.3f %8.3f %8.3f %8.3f %6.2f %8.2f %8.2f %8.2f %8.1f\n", count,
              load, instances.times().prototypes,
              instances.times().create + instances.times().transforms + instances.times().commit,
              stats.seconds, bare.single_seconds, bare.packet_seconds, bare.best() / stats.seconds,
              stats.rays.camera / stats.seconds / 1e6, stats.rays.shadow / stats.seconds / 1e6,
              stats.rays.total() / stats.seconds / 1e6, peak_mib());
  return 0;
}

/// One row of the scaling table: the stages of a still of N tori at width x height
/// (4 spp), each timed on its own, on `threads` threads (0: all), in a process of its
/// own for its peak memory. Every stage of the process is timed, tearing down included,
/// so that the stages add up to the process's wall time (the driver's `process` column,
/// as /usr/bin/time sees it) but for starting and exiting the process.
int run_stages(long count, int width, int height, int threads) {
  const auto start = Clock::now();
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<std::size_t>(threads));
  double load = 0;
  auto scene = std::make_unique<quatray::Scene>(load_scatter(count, load));
  auto t = Clock::now();
  auto device =
      std::make_unique<quatray::Device>(threads > 0 ? "threads=" + std::to_string(threads) : "");
  const double device_seconds = since(t);
  auto instances = std::make_unique<quatray::InstancedScene>(*device, *scene);
  const quatray::InstanceTimes times = instances->times();
  quatray::RenderStats stats;
  const quatray::Image image =
      quatray::render(*scene, *instances, {width, height, 4, 0, false, 0}, stats);
  const std::string png = std::filesystem::temp_directory_path() /
                          ("quatray-bench-" + std::to_string(::getpid()) + ".png");
  t = Clock::now();
  quatray::write_image(image, png, false);
  const double write = since(t);
  t = Clock::now();
  instances.reset();
  device.reset();
  scene.reset();
  const double teardown = since(t);
  const double whole = since(start);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double cpu = usage.ru_utime.tv_sec + usage.ru_utime.tv_usec / 1e6 + usage.ru_stime.tv_sec +
                     usage.ru_stime.tv_usec / 1e6;
  // The image's bytes, for the driver to compare runs on 1 and 2 threads.
  std::ifstream file(png, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::filesystem::remove(png);
  uint64_t digest = 1469598103934665603ull;  // FNV-1a of the PNG file
  for (unsigned char c : bytes) digest = (digest ^ c) * 1099511628211ull;
  const double sum = load + device_seconds + times.prototypes + times.create + times.pose +
                     times.transforms + times.commit + stats.seconds + write + teardown;
  std::printf(
      "%9ld %9s %3d %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f %6.3f "
      "%6.3f %6.2f %7.1f  %016llx",
      count, (std::to_string(width) + "x" + std::to_string(height)).c_str(),
      threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()), load,
      device_seconds, times.prototypes, times.create, times.pose, times.transforms, times.commit,
      stats.seconds, write, teardown, sum, whole, cpu, peak_mib(),
      static_cast<unsigned long long>(digest));
  return 0;
}

int run_scaling(const char* self) {
  std::printf(
      "a still of N tori, 4 spp, 2 lights with shadows; seconds per stage: load = parse and\n"
      "scatter, embree = the device, proto = prototypes built, create = the Embree instances\n"
      "made and attached, pose = the nodes posed, xform = every instance's transform worked\n"
      "out and given to Embree, commit = the top-level BVH, trace = the frame, write = sRGB +\n"
      "PNG + file, free = instances, device and scene torn down; sum = those stages, main =\n"
      "main's own wall time, cpu = its user + system CPU seconds (all threads), process = the\n"
      "wall time /usr/bin/time gives the process; png = FNV-1a of the file (equal = the same\n"
      "image)\n");
  std::printf("%9s %9s %3s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %6s %7s  %-16s %7s\n",
              "N", "pixels", "thr", "load", "embree", "proto", "create", "pose", "xform", "commit",
              "trace", "write", "free", "sum", "main", "cpu", "peakMiB", "png", "process");
  std::fflush(stdout);
  struct Row {
    long count;
    int width, height, threads;
  };
  const std::vector<Row> rows = {{1000, 1280, 720, 0},   {10000, 1280, 720, 0},
                                 {100000, 1280, 720, 0}, {1000000, 1280, 720, 0},
                                 {10000, 640, 360, 0},   {10000, 2560, 1440, 0},
                                 {1000, 1280, 720, 1},   {1000, 1280, 720, 2},
                                 {100000, 1280, 720, 1}, {100000, 1280, 720, 2}};
  const std::string timing =
      std::filesystem::temp_directory_path() / ("quatray-bench-time-" + std::to_string(::getpid()));
  for (const Row& r : rows) {
    const std::string command = "/usr/bin/time -f %e -o " + timing + " \"" + self + "\" --stages " +
                                std::to_string(r.count) + " " + std::to_string(r.width) + " " +
                                std::to_string(r.height) + " " + std::to_string(r.threads);
    std::fflush(stdout);
    if (std::system(command.c_str()) != 0) return 1;
    std::ifstream elapsed(timing);
    double process = 0;
    elapsed >> process;
    std::printf(" %7.2f\n", process);
  }
  std::filesystem::remove(timing);
  return 0;
}

/// What loading cannot beat: libyaml reading the file's events and nothing else
/// (best of five), the floor the 0.21 s refers to.
double libyaml_alone(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  double best = 1e30;
  for (int run = 0; run < 5; ++run) {
    const auto t = Clock::now();
    yaml_parser_t parser;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char*>(text.data()),
                                 text.size());
    for (bool more = true; more;) {
      yaml_event_t event;
      if (!yaml_parser_parse(&parser, &event)) break;
      more = event.type != YAML_STREAM_END_EVENT;
      yaml_event_delete(&event);
    }
    yaml_parser_delete(&parser);
    best = std::min(best, since(t));
  }
  return best;
}

int run_load(long count) {
  const std::string path =
      quatray::bench::temporary_file("nodes", quatray::bench::node_scene(count));
  const auto bytes = std::filesystem::file_size(path);
  const double before = peak_mib();
  std::vector<double> times;
  std::size_t nodes = 0;
  double after_first = 0;
  for (int run = 0; run < 5; ++run) {  // best and median of five: this machine is noisy
    const auto t = Clock::now();
    const quatray::Scene scene = quatray::load_scene(path);
    times.push_back(since(t));
    nodes = scene.nodes.size();
    if (run == 0) after_first = peak_mib();
  }
  const double events_only = libyaml_alone(path);
  std::filesystem::remove(path);
  std::sort(times.begin(), times.end());
  std::printf(
      "load: %ld nodes, %.1f MB file: best %.3f s, median %.3f s of 5; peak %.1f MiB (%.1f MiB "
      "before loading); libyaml alone reads its events in %.3f s (best of 5)\n",
      count, bytes / 1e6, times.front(), times[2], after_first, before, events_only);
  return nodes == static_cast<std::size_t>(count + 1) ? 0 : 1;
}

int run_animation(long count, int frames) {
  const std::string scene =
      quatray::bench::temporary_file("spin", quatray::bench::scatter_scene(count, true, 1));
  const std::string folder = std::filesystem::temp_directory_path() /
                             ("quatray-bench-frames-" + std::to_string(::getpid()));
  std::printf("animate: %ld spinning tori, %d frames, 1280x720, 1 spp, PNGs written\n", count,
              frames);
  std::fflush(stdout);
  const std::string command = std::string("/usr/bin/time -f '  peak %M KiB' \"") + QUATRAY_BINARY +
                              "\" animate " + scene + " --frames 0-" + std::to_string(frames - 1) +
                              " -o " + folder + "/f_####.png 2>&1 | grep -v '^animate: frame'";
  const int status = std::system(command.c_str());
  std::filesystem::remove_all(folder);
  std::filesystem::remove(scene);
  return status == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() == 2 && args[0] == "--one") return run_one(std::stol(args[1]));
  if (args.size() == 2 && args[0] == "--load") return run_load(std::stol(args[1]));
  if (args.size() == 1 && args[0] == "--scaling") return run_scaling(argv[0]);
  if (args.size() == 2 && args[0] == "--skinning")
    return quatray::bench::run_skinning(std::stol(args[1]));
  if ((args.size() == 2 || args.size() == 3) && args[0] == "--model")
    return quatray::bench::run_model(args[1], args.size() == 3 ? std::stoi(args[2]) : 60);
  if (args.size() >= 2 && args[0] == "--moment")
    return quatray::bench::run_moments({args.begin() + 1, args.end()});
  if (args.size() >= 2 && args[0] == "--labels")
    return quatray::bench::run_labels({args.begin() + 1, args.end()});
  if (args.size() == 5 && args[0] == "--stages")
    return run_stages(std::stol(args[1]), std::stoi(args[2]), std::stoi(args[3]),
                      std::stoi(args[4]));
  if (args.size() == 3 && args[0] == "--animate")
    return run_animation(std::stol(args[1]), std::stoi(args[2]));
  if (args.size() == 3 && args[0] == "--instances")
    return quatray::bench::write_instance_files(std::stol(args[1]), args[2]);
  if (args.size() == 3 &&
      args[0] == "--scene") {  // the benchmark scene, to render or compare elsewhere
    std::ofstream(args[2]) << quatray::bench::scatter_scene(std::stol(args[1]));
    return 0;
  }
  for (const auto& a : args)
    if (a.empty() || a.find_first_not_of("0123456789") != std::string::npos) {
      std::fprintf(stderr, "usage: see the comment at the top of bench/quatray_bench.cpp\n");
      return 2;
    }
  std::vector<std::string> counts = args;
  if (counts.empty()) counts = {"1", "1000", "100000", "1000000"};
  std::printf(
      "1280x720, 4 spp, tori of 2304 triangles, %u hardware threads; bare = the same camera and\n"
      "shadow rays through the same Embree scene, single rays / packets of 2x2 pixels x 4 "
      "samples;\n"
      "eff = best bare / "
      "quatray\n",
      std::thread::hardware_concurrency());
  std::printf("%9s %7s %7s %7s %8s %8s %8s %6s %8s %8s %8s %8s\n", "N", "load s", "proto s",
              "top s", "frame s", "bare1 s", "bare16 s", "eff", "cam M/s", "shd M/s", "all M/s",
              "peak MiB");
  std::fflush(stdout);
  for (const auto& n : counts) {
    const std::string command = std::string("\"") + argv[0] + "\" --one " + n;
    if (std::system(command.c_str()) != 0) return 1;
  }
  return 0;
}
