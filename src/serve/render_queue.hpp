#pragma once
// Renders one at a time, fairly between clients, and only the newest of each client's:
// a new request from a client raises the stop flag of that client's render in progress
// (it stops at its next tile) and of its request still waiting, whose place in the line
// the new one takes. Clients take turns in the order they started waiting, so twenty
// tabs dragging sliders each get pictures, and the work waiting is at most one render
// per client. Requests that name no client are one client, the anonymous one: among
// them the newest wins, as a single page's would.

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "serve/reply.hpp"

namespace quatray::serve {

class RenderQueue {
 public:
  using Job = std::function<Reply(const std::atomic<bool>& cancel)>;

  /// Runs `job` for `client` when its turn comes; 503 when a newer request of the same
  /// client superseded it (before it ran or while it ran), when more than kMaxClients
  /// clients are waiting, or when the queue is closed. `client_gone`, if given, is asked
  /// now and then while the request waits and while it runs: true drops it (nobody is
  /// waiting for the answer).
  Reply run(const std::string& client, const Job& job,
            const std::function<bool()>& client_gone = {});
  /// Raises every flag and refuses what comes later (the server is stopping).
  void cancel_all();
  /// Requests waiting their turn (not the one running).
  std::size_t waiting();

  /// Clients that may wait at once: each waiting request holds one of the server's threads.
  static constexpr std::size_t kMaxClients = 32;

 private:
  struct Ticket {
    explicit Ticket(std::string who) : client(std::move(who)) {}
    std::string client;
    std::atomic<bool> cancel{false};
  };
  /// Takes `mine` out of the line (if it is still in it) and wakes the others.
  void leave(const std::shared_ptr<Ticket>& mine);
  Reply run_now(const std::shared_ptr<Ticket>& mine, const Job& job,
                const std::function<bool()>& client_gone);

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::shared_ptr<Ticket>> waiting_;  ///< in turn order, one per client
  std::shared_ptr<Ticket> running_;
  bool closed_ = false;
};

}  // namespace quatray::serve
