#include "image/frame_writer.hpp"

#include <chrono>

#include "image/image_file.hpp"

namespace quatray {

namespace {
constexpr std::size_t kMaxQueued = 2;
}  // namespace

FrameWriter::FrameWriter(int width, int height, bool alpha, std::optional<GifSettings> gif)
    : width_(width), height_(height), alpha_(alpha) {
  if (gif) gif_ = std::make_unique<GifWriter>(gif->path, width, height, gif->fps);
  thread_ = std::thread([this] { run(); });
}

FrameWriter::~FrameWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void FrameWriter::write(Image image, std::string path) {
  enqueue({std::move(image), std::move(path)});
}

void FrameWriter::reuse(std::string path) {
  if (gif_) enqueue({std::nullopt, std::move(path)});
}

void FrameWriter::enqueue(Job job) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < kMaxQueued || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(std::move(job));
  changed_.notify_all();
}

void FrameWriter::finish() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return queue_.empty() || error_; });
    closing_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (error_) std::rethrow_exception(error_);
  if (gif_) {
    gif_->close();
    gif_.reset();
  }
}

double FrameWriter::busy_seconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return busy_;
}

void FrameWriter::handle(Job& job) {
  if (job.image) {
    if (!job.path.empty()) write_image(*job.image, job.path, alpha_);
    if (gif_) gif_->append(encode_srgb8(*job.image, 3));
  } else if (gif_) {
    gif_->append(read_rgb8(job.path, width_, height_));
  }
}

void FrameWriter::run() {
  while (true) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || closing_; });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
    }
    const auto start = std::chrono::steady_clock::now();
    try {
      arena_.execute([&] { handle(job); });
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      queue_.clear();
      changed_.notify_all();
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    busy_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    queue_.pop_front();
    changed_.notify_all();
  }
}

}  // namespace quatray
