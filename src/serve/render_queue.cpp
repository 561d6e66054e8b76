#include "serve/render_queue.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <thread>

namespace quatray::serve {

namespace {

/// How often a request asks whether its client is still there.
constexpr auto kClientCheck = std::chrono::milliseconds(20);

Reply superseded() {
  return text_reply(503, "superseded by a newer render request");
}

void say_gone() {
  std::fprintf(stderr, "quatray: a render stopped: its client went away\n");
}

}  // namespace

void RenderQueue::leave(const std::shared_ptr<Ticket>& mine) {
  const auto it = std::find(waiting_.begin(), waiting_.end(), mine);
  if (it != waiting_.end()) waiting_.erase(it);
  changed_.notify_all();
}

Reply RenderQueue::run(const std::string& client, const Job& job,
                       const std::function<bool()>& client_gone) {
  auto mine = std::make_shared<Ticket>(client);
  std::unique_lock<std::mutex> lock(mutex_);
  if (closed_) return text_reply(503, "the server is stopping");
  if (running_ && running_->client == client) running_->cancel = true;
  const auto same = std::find_if(waiting_.begin(), waiting_.end(),
                                 [&](const auto& t) { return t->client == client; });
  if (same != waiting_.end()) {
    (*same)->cancel = true;
    *same = mine;  // the newest request keeps the client's place in line
  } else if (waiting_.size() >= kMaxClients) {
    return text_reply(503, "too many clients waiting for a render; try again");
  } else {
    waiting_.push_back(mine);
  }
  changed_.notify_all();
  for (;;) {
    if (mine->cancel) {
      leave(mine);
      return superseded();
    }
    if (!running_ && waiting_.front() == mine) break;
    changed_.wait_for(lock, kClientCheck);
    if (client_gone && !mine->cancel) {
      lock.unlock();
      const bool gone = client_gone();
      lock.lock();
      if (gone) {
        say_gone();
        leave(mine);
        return superseded();
      }
    }
  }
  waiting_.pop_front();
  running_ = mine;
  lock.unlock();
  Reply reply;
  try {
    reply = run_now(mine, job, client_gone);
  } catch (...) {
    lock.lock();
    running_.reset();
    changed_.notify_all();
    throw;
  }
  lock.lock();
  running_.reset();
  changed_.notify_all();
  return mine->cancel ? superseded() : reply;
}

Reply RenderQueue::run_now(const std::shared_ptr<Ticket>& mine, const Job& job,
                           const std::function<bool()>& client_gone) {
  // The watchdog waits on `finished` rather than sleeping, so that a render that ends
  // does not wait for its watchdog's next check: a sleep of kClientCheck added 0-20 ms
  // to every answer (10 ms on average, half of an idle machine's first pass).
  std::mutex finish_mutex;
  std::condition_variable finished;
  bool done = false;
  std::thread watchdog;
  if (client_gone)
    watchdog = std::thread([&] {
      std::unique_lock<std::mutex> lock(finish_mutex);
      while (!finished.wait_for(lock, kClientCheck, [&] { return done; })) {
        lock.unlock();
        const bool gone = client_gone();
        lock.lock();
        if (gone && !done) {
          say_gone();
          mine->cancel = true;
          return;
        }
      }
    });
  const auto finish = [&] {
    {
      std::lock_guard<std::mutex> lock(finish_mutex);
      done = true;
    }
    finished.notify_all();
    if (watchdog.joinable()) watchdog.join();
  };
  try {
    Reply reply = job(mine->cancel);
    finish();
    return reply;
  } catch (const Superseded&) {
    finish();
    return superseded();
  } catch (...) {
    finish();
    throw;
  }
}

std::size_t RenderQueue::waiting() {
  std::lock_guard<std::mutex> lock(mutex_);
  return waiting_.size();
}

void RenderQueue::cancel_all() {
  std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  if (running_) running_->cancel = true;
  for (const auto& t : waiting_) t->cancel = true;
  changed_.notify_all();
}

}  // namespace quatray::serve
