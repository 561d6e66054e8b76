#pragma once
// `quatray serve` as a child process for tests: started on a port it picks itself
// (--port 0; it prints its URL), asked with curl, stopped with SIGTERM.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <regex>
#include <thread>

#include "cli_support.hpp"

namespace quatray::test {

inline bool eventually(const std::function<bool()>& done, int seconds = 60) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return done();
}

/// `quatray serve SCENE --port 0 ARGS` as a child; SIGTERM and a wait when it goes.
class ServeProcess {
 public:
  ServeProcess(const TempDir& dir, const std::string& scene, const std::string& args = "")
      : dir_(dir) {
    const std::string out = dir.file("serve.out"), err = dir.file("serve.err");
    pid_ = ::fork();
    if (pid_ == 0) {
      const std::string command = "exec " + test::quatray_binary() + " serve " + scene +
                                  " --port 0 " + args + " >" + out + " 2>" + err;
      ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    const std::regex url_line("(http://[^ \n]+/)\n");
    eventually([&] {
      std::smatch m;
      const std::string text = slurp(out);
      if (std::regex_search(text, m, url_line)) url_ = m[1];
      return !url_.empty();
    });
  }
  ~ServeProcess() {
    if (pid_ > 0 && status_ < 0) stop();
  }
  const std::string& url() const { return url_; }
  pid_t pid() const { return pid_; }

  /// SIGTERM; the exit status (or -1 when it did not end by itself).
  int stop() {
    ::kill(pid_, SIGTERM);
    int raw = 0;
    if (!eventually([&] { return ::waitpid(pid_, &raw, WNOHANG) == pid_; })) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &raw, 0);
      return status_ = -1;
    }
    return status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  }

  /// GET path; the status code, the body in `body_file`.
  int get(const std::string& path, const std::string& body_file) const {
    const std::string command = "curl -s -g --max-time 120 -o " + body_file +
                                " -w '%{http_code}' '" + url_ + path.substr(1) + "' >" +
                                dir_.file("code.txt");
    std::system(command.c_str());
    return std::atoi(slurp(dir_.file("code.txt")).c_str());
  }

 private:
  const TempDir& dir_;
  pid_t pid_ = -1;
  int status_ = -1;
  std::string url_;
};

}  // namespace quatray::test
