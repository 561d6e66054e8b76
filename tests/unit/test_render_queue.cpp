// serve's render queue (serve/render_queue.hpp) in one process: a client's newer request
// stops its older one, clients take turns in the order they came, the line is bounded.
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "serve/render_queue.hpp"

using quatray::serve::RenderQueue;
using quatray::serve::Reply;

namespace {

/// A job that records that it started, then waits until released (or cancelled).
struct Gate {
  std::mutex mutex;
  std::vector<std::string> started;
  std::atomic<bool> open{false};

  RenderQueue::Job job(const std::string& name) {
    return [this, name](const std::atomic<bool>& cancel) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        started.push_back(name);
      }
      while (!open && !cancel) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      return Reply{200, "text/plain", name, {}, {}};
    };
  }
  std::vector<std::string> order() {
    std::lock_guard<std::mutex> lock(mutex);
    return started;
  }
  bool has_started(const std::string& name) {
    std::lock_guard<std::mutex> lock(mutex);
    return std::find(started.begin(), started.end(), name) != started.end();
  }
};

bool soon(const std::function<bool()>& done) {
  for (int i = 0; i < 5000 && !done(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return done();
}

}  // namespace

TEST_CASE("render queue: a client's newer request stops its older one, not another client's",
          "[serve]") {
  RenderQueue queue;
  Gate gate;
  Reply a1, b1, a2;
  std::thread first([&] { a1 = queue.run("a", gate.job("a1")); });
  REQUIRE(soon([&] { return gate.has_started("a1"); }));
  std::thread second([&] { b1 = queue.run("b", gate.job("b1")); });
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  CHECK_FALSE(gate.has_started("b1"));  // one render at a time
  std::thread third([&] { a2 = queue.run("a", gate.job("a2")); });
  first.join();  // stopped by a2
  CHECK(a1.status == 503);
  // b waited before a2 did: b's turn first.
  REQUIRE(soon([&] { return gate.order().size() >= 2; }));
  CHECK(gate.order()[1] == "b1");
  gate.open = true;
  second.join();
  third.join();
  CHECK(b1.status == 200);
  CHECK(a2.status == 200);
  CHECK(a2.body == "a2");
}

TEST_CASE("render queue: requests without a client are one client, the newest wins", "[serve]") {
  RenderQueue queue;
  Gate gate;
  std::vector<Reply> replies(4);
  std::vector<std::thread> threads;
  threads.emplace_back([&] { replies[0] = queue.run("", gate.job("0")); });
  REQUIRE(soon([&] { return gate.has_started("0"); }));
  for (int i = 1; i < 4; ++i) {
    threads.emplace_back([&, i] { replies[i] = queue.run("", gate.job(std::to_string(i))); });
    REQUIRE(soon([&] { return gate.has_started(std::to_string(i)); }));
  }
  REQUIRE(soon([&] { return gate.has_started("3"); }));
  gate.open = true;
  for (auto& t : threads) t.join();
  for (int i = 0; i < 3; ++i) CHECK(replies[i].status == 503);
  CHECK(replies[3].status == 200);
  // Each stopped the one before it, which then gave way; the last one ran to the end.
  const std::vector<std::string> order = gate.order();
  CHECK(order.back() == "3");
  CHECK(std::is_sorted(order.begin(), order.end()));
}

TEST_CASE("render queue: the line holds one request per client, and so many clients", "[serve]") {
  RenderQueue queue;
  Gate gate;
  std::vector<Reply> replies(RenderQueue::kMaxClients + 2);
  std::mutex replied;
  std::vector<std::thread> threads;
  threads.emplace_back([&] {
    const Reply r = queue.run("running", gate.job("running"));
    std::lock_guard<std::mutex> lock(replied);
    replies[0] = r;
  });
  REQUIRE(soon([&] { return gate.has_started("running"); }));
  for (std::size_t i = 1; i < replies.size(); ++i) {
    threads.emplace_back([&, i] {
      const Reply r = queue.run("c" + std::to_string(i), gate.job(std::to_string(i)));
      std::lock_guard<std::mutex> lock(replied);
      replies[i] = r;
    });
    if (i <= RenderQueue::kMaxClients) REQUIRE(soon([&] { return queue.waiting() == i; }));
  }
  // kMaxClients wait; the one more is told to try again, at once.
  REQUIRE(soon([&] {
    std::lock_guard<std::mutex> lock(replied);
    return replies.back().status == 503;
  }));
  CHECK(replies.back().body.find("too many clients") != std::string::npos);
  gate.open = true;
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i + 1 < replies.size(); ++i) CHECK(replies[i].status == 200);
  // Each in the order it came.
  const std::vector<std::string> order = gate.order();
  REQUIRE(order.size() == replies.size() - 1);
  for (std::size_t i = 1; i < order.size(); ++i) CHECK(order[i] == std::to_string(i));

  queue.cancel_all();
  CHECK(queue.run("late", gate.job("late")).status == 503);
}
