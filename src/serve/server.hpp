#pragma once
// `serve`'s HTTP side (cpp-httplib): routes, request limits, "latest wins" for renders
// and the Server-Sent Events stream. What a scene endpoint answers comes from the
// handlers the command line gives it (cli/serve_command.cpp): this module knows HTTP,
// queries and files changing, not scenes, and reads no file itself.
//
// Routes: GET / and /ui/* (the page, compiled in: serve/ui_files.hpp), /render.png,
// /explain.json, /api/params, /events; anything else 404.

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "serve/query.hpp"

namespace httplib {
class Server;
}

namespace quatray::serve {

/// An answer: status, media type and body.
struct Reply {
  int status = 200;
  std::string content_type;
  std::string body;
};

/// A plain-text answer.
Reply text_reply(int status, const std::string& message);

/// Thrown by a render handler whose cancel flag was raised: a newer render took its place.
struct Superseded {};

struct Handlers {
  /// /render.png: the PNG, 400 for a bad query, 422 while the scene does not load.
  /// `cancel` is raised when a newer render arrives (or the server stops); the handler
  /// then throws Superseded (or returns anything: it is not sent).
  std::function<Reply(const MomentQuery&, const std::atomic<bool>& cancel)> render_png;
  /// /explain.json.
  std::function<Reply(const MomentQuery&)> explain_json;
  /// /api/params: the scene's parameters as JSON.
  std::function<Reply()> params_json;
};

/// One render at a time; a newer request raises the flag of the one in progress (which
/// stops at its next tile) and of any still waiting, so work never queues up.
class LatestWins {
 public:
  /// Runs `job` once every earlier job has finished; 503 when a newer one superseded it.
  /// `client_gone`, if given, is asked now and then while the job runs: true raises its
  /// flag too (nobody is waiting for the answer).
  Reply run(const std::function<Reply(const std::atomic<bool>&)>& job,
            const std::function<bool()>& client_gone = {});
  /// Raises every flag (the server is stopping).
  void cancel_all();

 private:
  std::mutex state_, work_;
  std::shared_ptr<std::atomic<bool>> latest_;
  bool closed_ = false;
};

class Server {
 public:
  explicit Server(Handlers handlers);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Binds host:port (0: any free port) and returns the port; throws std::runtime_error.
  int bind(const std::string& host, int port);
  /// Serves until stop().
  void run();
  /// Ends run(): cancels the render in progress and closes every event stream. Any thread.
  void stop();
  /// Sends `event: NAME` with `data` (each line of it prefixed) to every /events client.
  void broadcast(const std::string& name, const std::string& data);
  /// Sent to each /events client as it connects, after the stream opens (e.g. the
  /// scene's current errors); empty: nothing.
  void set_greeting(const std::string& event);

 private:
  struct Events;
  void add_routes();

  Handlers handlers_;
  LatestWins renders_;
  std::unique_ptr<Events> events_;
  std::unique_ptr<httplib::Server> http_;
};

/// The text of one Server-Sent Event: "event: NAME\ndata: LINE\n...\n\n".
std::string sse_event(const std::string& name, const std::string& data);

}  // namespace quatray::serve
