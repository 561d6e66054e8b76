#pragma once
// `serve`'s HTTP side (cpp-httplib): routes, request limits, "latest wins" for renders
// and the Server-Sent Events stream. What a scene endpoint answers comes from the
// handlers the command line gives it (cli/serve_command.cpp): this module knows HTTP,
// queries and files changing, not scenes, and reads no file itself.
//
// A render request may name its client (a page, a tab) in the header X-Quatray-Client:
// renders take turns between clients (serve/render_queue.hpp).
//
// Routes: GET / and /ui/* (the page, compiled in: serve/ui_files.hpp), /render.png,
// /explain.json, /api/nodes, /api/params, /api/pick, /events; anything else 404.

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "serve/query.hpp"
#include "serve/render_queue.hpp"
#include "serve/reply.hpp"

namespace httplib {
class Server;
}

namespace quatray::serve {

struct Handlers {
  /// /render.png: the PNG, 400 for a bad query, 422 while the scene does not load.
  /// `cancel` is raised when a newer render of the same client arrives, the client goes
  /// away or the server stops (serve/render_queue.hpp); the handler then throws
  /// Superseded (or returns anything: it is not sent).
  std::function<Reply(const MomentQuery&, const std::atomic<bool>& cancel)> render_png;
  /// /explain.json.
  std::function<Reply(const MomentQuery&)> explain_json;
  /// /api/nodes: explain's layout with a few copies of each node (the page's node panel).
  std::function<Reply(const MomentQuery&)> nodes_json;
  /// /api/params: the scene's parameters as JSON.
  std::function<Reply()> params_json;
  /// /api/pick: the node under a point of the picture, as JSON.
  std::function<Reply(const MomentQuery&)> pick_json;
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
  RenderQueue renders_;
  std::unique_ptr<Events> events_;
  std::unique_ptr<httplib::Server> http_;
};

/// The text of one Server-Sent Event: "event: NAME\ndata: LINE\n...\n\n".
std::string sse_event(const std::string& name, const std::string& data);

}  // namespace quatray::serve
