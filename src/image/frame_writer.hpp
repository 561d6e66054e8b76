#pragma once
// Writing an animation's frames on a thread of its own, so encoding and writing
// overlap with rendering the next frame. Each frame file is written atomically;
// an optional animated GIF collects the frames in order.

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <tbb/task_arena.h>

#include "image/gif_writer.hpp"
#include "render/image.hpp"

namespace quatray {

struct GifSettings {
  std::string path;
  double fps = 24;
};

class FrameWriter {
 public:
  FrameWriter(int width, int height, bool alpha, std::optional<GifSettings> gif);
  /// Stops the thread; a GIF not yet finished is discarded.
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// Queues a rendered frame for `path` (empty: only the GIF). Blocks while two frames
  /// wait. Rethrows the writer's first error.
  void write(Image image, std::string path);
  /// Queues an existing frame file (kept by --skip-existing) for the GIF, if any.
  void reuse(std::string path);
  /// Waits for every queued frame, closes the GIF; rethrows the first error.
  void finish();
  /// Seconds the writer spent encoding and writing.
  double busy_seconds() const;

 private:
  struct Job {
    std::optional<Image> image;  ///< nothing: read `path` back for the GIF
    std::string path;
  };
  /// Blocks while two jobs wait; rethrows the writer's first error.
  void enqueue(Job job);
  void run();
  void handle(Job& job);

  int width_, height_;
  bool alpha_;
  std::unique_ptr<GifWriter> gif_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool closing_ = false;
  std::exception_ptr error_;
  double busy_ = 0;
  /// Encoding runs in an arena of its own with one slot, so its parallel loops stay on
  /// this thread: they must overlap the renderer, not take its threads (with --threads 1,
  /// a parallel encode made the renderer wait for it).
  tbb::task_arena arena_{1};
  std::thread thread_;
};

}  // namespace quatray
