#include "serve/server.hpp"

#include <httplib.h>

#include <cctype>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <stdexcept>
#include <vector>

#include "serve/peer.hpp"
#include "serve/ui_files.hpp"

namespace quatray::serve {

namespace {

/// Requests are GETs with short URLs: anything bigger is refused before it is read.
constexpr std::size_t kMaxBody = 1024;
/// Threads that answer requests. An /events stream holds one while it is open, and so
/// does a render waiting its turn (one per client, RenderQueue::kMaxClients at most):
/// both are capped so that some stay free for the page, explain and pick.
constexpr std::size_t kThreads = 64;
constexpr std::size_t kMaxStreams = 24;
/// Connections the kernel holds before they are accepted (cpp-httplib's own is 5).
constexpr int kBacklog = 512;
/// Events a stream holds for a client that does not read before it drops the oldest.
constexpr std::size_t kMaxQueued = 32;
/// A comment line this often keeps proxies and browsers from closing a quiet stream,
/// and lets a stream notice that its client went away.
constexpr auto kKeepAlive = std::chrono::seconds(10);
/// Names a client in X-Quatray-Client: short, and plain enough to print.
bool is_client_name(const std::string& name) {
  if (name.empty() || name.size() > 64) return false;
  for (char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') return false;
  return true;
}

/// Ends a streamed answer whose client stopped reading or went away.
struct ClientGone {};

void send(httplib::Response& res, const Reply& reply) {
  res.status = reply.status;
  if (reply.stream) {
    res.set_chunked_content_provider(reply.content_type,
                                     [stream = reply.stream](std::size_t, httplib::DataSink& sink) {
                                       try {
                                         stream([&](const std::string& piece) {
                                           if (!sink.write(piece.data(), piece.size()))
                                             throw ClientGone{};
                                         });
                                       } catch (const ClientGone&) {
                                         return false;
                                       }
                                       sink.done();
                                       return true;
                                     });
  } else {
    res.set_content(reply.body, reply.content_type);
  }
  res.set_header("Cache-Control", "no-store");
  if (!reply.timing.empty()) res.set_header("Server-Timing", reply.timing);
}

/// A route answered by one handler of the moment its query names; a bad query is a 400.
std::function<void(const httplib::Request&, httplib::Response&)> moment_route(
    QueryFor kind, std::function<Reply(const MomentQuery&)> handler) {
  return [kind, handler = std::move(handler)](const httplib::Request& req, httplib::Response& res) {
    try {
      send(res, handler(parse_moment_query(req.params, kind)));
    } catch (const BadQuery& e) {
      send(res, text_reply(400, e.message));
    }
  };
}

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

std::string sse_event(const std::string& name, const std::string& data) {
  std::string out = "event: " + name + "\n";
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = data.find('\n', start);
    out += "data: " + data.substr(start, end - start) + "\n";
    if (end == std::string::npos || end + 1 == data.size()) break;
    start = end + 1;
  }
  return out + "\n";
}

/// The open /events streams, each with its queue of events not yet sent.
struct Server::Events {
  struct Stream {
    std::deque<std::string> queue;
  };
  std::mutex mutex;
  std::condition_variable wake;
  std::vector<std::shared_ptr<Stream>> streams;
  std::string greeting;
  bool stopping = false;
};

Server::Server(Handlers handlers)
    : handlers_(std::move(handlers)),
      events_(std::make_unique<Events>()),
      http_(std::make_unique<httplib::Server>()) {
  http_->new_task_queue = [] { return new httplib::ThreadPool(kThreads); };
  http_->set_payload_max_length(kMaxBody);
  http_->set_read_timeout(5);
  http_->set_write_timeout(5);
  http_->set_keep_alive_max_count(100);
  // cpp-httplib waits this long for a connection's first request as well as for its next
  // one, and closes it without an answer after: at 1 s, clients of a loaded machine
  // (twenty tabs dragging) that connected but had not written yet got empty replies. An
  // idle kept-alive connection holds a thread until this runs out, and stop() waits.
  http_->set_keep_alive_timeout(3);
  add_routes();
}

Server::~Server() = default;

int Server::bind(const std::string& host, int port) {
  const int bound = port == 0                         ? http_->bind_to_any_port(host)
                    : http_->bind_to_port(host, port) ? port
                                                      : -1;
  if (bound < 0)
    throw std::runtime_error("cannot listen on " + host + ":" + std::to_string(port) +
                             " (in use, or not an address of this machine)");
  widen_backlog(bound, kBacklog);
  return bound;
}

void Server::run() {
  http_->listen_after_bind();
}

void Server::stop() {
  renders_.cancel_all();
  {
    std::lock_guard<std::mutex> lock(events_->mutex);
    events_->stopping = true;
  }
  events_->wake.notify_all();
  http_->stop();
}

void Server::set_greeting(const std::string& event) {
  std::lock_guard<std::mutex> lock(events_->mutex);
  events_->greeting = event;
}

void Server::broadcast(const std::string& name, const std::string& data) {
  const std::string event = sse_event(name, data);
  {
    std::lock_guard<std::mutex> lock(events_->mutex);
    for (auto& stream : events_->streams) {
      if (stream->queue.size() >= kMaxQueued) stream->queue.pop_front();
      stream->queue.push_back(event);
    }
  }
  events_->wake.notify_all();
}

void Server::add_routes() {
  httplib::Server& http = *http_;
  http.Get("/render.png", [this](const httplib::Request& req, httplib::Response& res) {
    const auto start = std::chrono::steady_clock::now();
    try {
      const MomentQuery query = parse_moment_query(req.params, QueryFor::Render);
      const std::string client = req.get_header_value("X-Quatray-Client");
      if (!client.empty() && !is_client_name(client))
        return send(res, text_reply(400,
                                    "X-Quatray-Client: a client's name is 1 to 64 letters, "
                                    "digits, - and _"));
      int socket = -1;  // looked for at the first check: most renders end before it
      const auto gone = [&] {
        if (socket < 0)
          socket = connection_socket(req.remote_addr, req.remote_port, req.local_port);
        return socket >= 0 && peer_closed(socket);
      };
      Reply reply = renders_.run(
          client,
          [&](const std::atomic<bool>& cancel) { return handlers_.render_png(query, cancel); },
          gone);
      // The whole answer (its wait for a turn included), before its bytes are sent.
      char total[48];
      std::snprintf(total, sizeof total, "total;dur=%.1f", milliseconds_since(start));
      reply.timing += (reply.timing.empty() ? "" : ", ") + std::string(total);
      send(res, reply);
    } catch (const BadQuery& e) {
      send(res, text_reply(400, e.message));
    }
  });
  http.Get("/explain.json", moment_route(QueryFor::Explain, handlers_.explain_json));
  http.Get("/api/nodes", moment_route(QueryFor::Nodes, handlers_.nodes_json));
  http.Get("/api/pick", moment_route(QueryFor::Pick, handlers_.pick_json));
  http.Get("/api/params", [this](const httplib::Request&, httplib::Response& res) {
    send(res, handlers_.params_json());
  });
  http.Get("/events", [this](const httplib::Request&, httplib::Response& res) {
    auto stream = std::make_shared<Events::Stream>();
    {
      std::lock_guard<std::mutex> lock(events_->mutex);
      if (events_->streams.size() >= kMaxStreams)
        return send(res, text_reply(503, "too many open event streams"));
      // A comment first, so the client sees the stream open at once.
      stream->queue.push_back(": quatray\nretry: 1000\n\n" + events_->greeting);
      events_->streams.push_back(stream);
    }
    res.set_header("Cache-Control", "no-store");
    res.set_chunked_content_provider(
        "text/event-stream",
        [this, stream](std::size_t, httplib::DataSink& sink) {
          std::unique_lock<std::mutex> lock(events_->mutex);
          events_->wake.wait_for(lock, kKeepAlive,
                                 [&] { return events_->stopping || !stream->queue.empty(); });
          if (events_->stopping) return false;
          std::string out;
          for (const std::string& event : stream->queue) out += event;
          stream->queue.clear();
          lock.unlock();
          if (out.empty()) out = ": keep-alive\n\n";
          return sink.write(out.data(), out.size());
        },
        [this, stream](bool) {
          std::lock_guard<std::mutex> lock(events_->mutex);
          auto& all = events_->streams;
          for (auto it = all.begin(); it != all.end(); ++it)
            if (*it == stream) {
              all.erase(it);
              break;
            }
        });
  });
  http.Get("/", [](const httplib::Request&, httplib::Response& res) {
    const UiFile* page = find_ui_file("index.html");
    if (!page) return send(res, text_reply(404, "this build has no explorer page"));
    res.set_content(std::string(page->body), std::string(page->type));
  });
  http.Get(R"(/ui/([A-Za-z0-9_.-]+))", [](const httplib::Request& req, httplib::Response& res) {
    const UiFile* file = find_ui_file(req.matches[1].str());
    if (!file) return send(res, text_reply(404, "not found: " + req.path));
    res.set_content(std::string(file->body), std::string(file->type));
  });
  http.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (res.status == 404) send(res, text_reply(404, "not found: " + req.path));
  });
}

}  // namespace quatray::serve
