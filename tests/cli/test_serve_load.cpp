// quatray serve under load: twenty clients dragging at once (each firing requests without
// waiting for the answers, as a page does) all get pictures, superseded work is dropped
// rather than queued, memory stays bounded, and clients that never read their answers
// (or never finish asking) hold nobody else up.
#include <fstream>
#include <map>
#include <sstream>

#include "serve_support.hpp"

using namespace quatray;
using test::eventually;
using test::ServeProcess;
using test::slurp;
using test::TempDir;

namespace {

const std::string kScene =
    "params:\n"
    "  phi: {value: 30, min: 0, max: 90, step: 1}\n"
    "animation: {duration: 2, fps: 4}\n"
    "output: {width: 320, height: 200, samples: 16}\n"
    "camera: {position: [0, 0, 6]}\n"
    "lights: [{type: point, position: [2, 4, 5], intensity: 20}]\n"
    "nodes:\n"
    "  - name: bar\n"
    "    shape: box\n"
    "    scale: [2, 0.3, 0.3]\n"
    "    rotate: {axis: [0, 0, 1], angle: \"=phi\"}\n"
    "    animate: {spin: {axis: [0, 1, 0], speed: 90}}\n";

constexpr int kClients = 20;
constexpr int kBurst = 15;  ///< requests each client fires, 20 ms apart, before its last one

/// Peak resident memory of a process in KiB (VmHWM), 0 when unknown.
long peak_rss_kib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
  return 0;
}

std::string port_of(const std::string& url) {
  const std::size_t colon = url.rfind(':');
  return url.substr(colon + 1, url.size() - colon - 2);
}

}  // namespace

TEST_CASE("serve under twenty dragging clients and three that never read", "[serve]") {
  TempDir dir;
  const std::string scene = dir.write("scene.yaml", kScene);
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  const std::string url = server.url(), port = port_of(url);

  // Three clients that hold a connection and never read: one never finishes its request,
  // one asks for a picture, one asks for the page's script a hundred times over.
  const std::string hold = dir.write(
      "hold.sh",
      "exec 3<>/dev/tcp/127.0.0.1/" + port +
          "\n"
          "case $1 in\n"
          "  half) printf 'GET /render.png?t=1 HTTP/1.1\\r\\nHost: x\\r\\n' >&3 ;;\n"
          "  render) printf 'GET /render.png?width=900&height=900 HTTP/1.1\\r\\nHost: "
          "x\\r\\n\\r\\n'"
          " >&3 ;;\n"
          "  many) for i in $(seq 1 100); do printf 'GET /ui/explorer.js HTTP/1.1\\r\\nHost: "
          "x\\r\\n\\r\\n'; done >&3 ;;\n"
          "esac\n"
          "touch " +
          dir.file("holding.$1") + "\nexec sleep 300\n");
  // (exec: the pid is the sleep that holds the connection; no output: nothing keeps a
  // pipe of this process open after it ends.)
  std::system(("for k in half render many; do bash " + hold + " $k >/dev/null 2>&1 & echo $! >>" +
               dir.file("holders.txt") + "; done")
                  .c_str());
  REQUIRE(eventually([&] {
    for (const char* k : {"half", "render", "many"})
      if (!std::ifstream(dir.file(std::string("holding.") + k))) return false;
    return true;
  }));

  // Each client: a burst of overlapping requests (a drag), then its last position.
  std::string script;
  for (int c = 0; c < kClients; ++c) {
    const std::string curl = "curl -s -o /dev/null --max-time 120 -H 'X-Quatray-Client: c" +
                             std::to_string(c) + "' -w '" + std::to_string(c) +
                             " %{http_code}\\n' ";
    script += "(for i in $(seq 1 " + std::to_string(kBurst) + "); do " + curl + "'" + url +
              "render.png?t='$i'&set.phi=" + std::to_string(c) + "' >>" + dir.file("burst.txt") +
              " & sleep 0.02; done; wait; " + curl + "'" + url +
              "render.png?t=7&set.phi=" + std::to_string(c) + "' >>" + dir.file("last.txt") +
              ") &\n";
  }
  std::system(("bash " + dir.write("drag.sh", script + "wait\n")).c_str());

  // Every client's last request got its picture.
  std::map<int, std::string> last;
  std::istringstream lines(slurp(dir.file("last.txt")));
  for (std::string client, code; lines >> client >> code;) last[std::stoi(client)] = code;
  CHECK(last.size() == static_cast<std::size_t>(kClients));
  for (const auto& [client, code] : last) {
    INFO("client " << client);
    CHECK(code == "200");
  }
  // The bursts: every request answered, with its picture or as superseded; most were
  // dropped (far more were asked than two cores could render meanwhile), not queued.
  std::istringstream burst(slurp(dir.file("burst.txt")));
  int answered = 0, pictures = 0;
  for (std::string client, code; burst >> client >> code;) {
    ++answered;
    INFO("client " << client << " answered " << code);
    CHECK((code == "200" || code == "503"));
    if (code == "200") ++pictures;
  }
  CHECK(answered == kClients * kBurst);
  CHECK(pictures < answered / 2);
  INFO("pictures " << pictures << " of " << answered);

  // The three that never read are still connected, and nobody waited for them.
  CHECK(std::system(("kill -0 $(cat " + dir.file("holders.txt") + ")").c_str()) == 0);
  CHECK(server.get("/render.png?t=0.5", dir.file("after.png")) == 200);
  CHECK(server.get("/explain.json?t=0.5", dir.file("after.json")) == 200);
  std::system(("kill $(cat " + dir.file("holders.txt") + ") 2>/dev/null").c_str());

  // Memory: the kept scene, a picture per thread at most; far below what queued work
  // (a picture per request) or a scene per request would take.
  const long peak = peak_rss_kib(server.pid());
  INFO("peak resident memory " << peak << " KiB");
  CHECK(peak > 0);
  CHECK(peak < 512 * 1024);
}

TEST_CASE("serve streams /explain.json: a scene of many copies is never whole in memory",
          "[serve]") {
  TempDir dir;
  // 30 000 copies: 28 MB of JSON, which the server once held twice over (+57 MB of peak).
  const std::string scene =
      dir.write("copies.yaml",
                "output: {width: 16, height: 9, samples: 1}\n"
                "camera: {position: [0, 0, 6]}\n"
                "nodes:\n"
                "  - {name: dots, shape: box, scale: 0.01,\n"
                "     scatter: {count: 30000, seed: 1, within: [[-1, -1, -1], [1, 1, 1]]}}\n");
  ServeProcess server(dir, scene);
  REQUIRE(!server.url().empty());
  REQUIRE(server.get("/api/nodes?copies=1", dir.file("small.json")) == 200);  // loaded
  const long before = peak_rss_kib(server.pid());
  REQUIRE(server.get("/explain.json?t=0.5", dir.file("all.json")) == 200);
  const long after = peak_rss_kib(server.pid());
  const std::string served = slurp(dir.file("all.json"));
  CHECK(served.size() > 25'000'000);
  CHECK(served == test::quatray_cli("explain " + scene + " --time 0.5 --json", dir).out);
  INFO("peak KiB before " << before << ", after " << after);
  CHECK(before > 0);
#ifndef __SANITIZE_ADDRESS__  // AddressSanitizer keeps freed memory in quarantine: no bound
  CHECK(after - before < 16 * 1024);
#endif
}
