#include "serve/peer.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>

#include <cerrno>

namespace quatray::serve {

namespace {

/// The address and port of a socket end as text and number; false for non-IP sockets.
bool end_of(const sockaddr_storage& a, std::string& address, int& port) {
  char text[INET6_ADDRSTRLEN] = {};
  if (a.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(a);
    inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
    port = ntohs(v4.sin_port);
  } else if (a.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(a);
    inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
    port = ntohs(v6.sin6_port);
  } else {
    return false;
  }
  address = text;
  return true;
}

}  // namespace

int connection_socket(const std::string& remote_addr, int remote_port, int local_port) {
  // Descriptors are handed out lowest first, and the server holds a few dozen.
  rlimit limit{};
  const int fds = ::getrlimit(RLIMIT_NOFILE, &limit) == 0 && limit.rlim_cur < 4096
                      ? static_cast<int>(limit.rlim_cur)
                      : 4096;
  for (int fd = 0; fd < fds; ++fd) {
    sockaddr_storage peer{}, local{};
    socklen_t peer_size = sizeof peer, local_size = sizeof local;
    if (::getpeername(fd, reinterpret_cast<sockaddr*>(&peer), &peer_size) != 0) continue;
    if (::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &local_size) != 0) continue;
    std::string peer_address, local_address;
    int peer_port = 0, port = 0;
    if (end_of(peer, peer_address, peer_port) && end_of(local, local_address, port) &&
        peer_port == remote_port && port == local_port && peer_address == remote_addr)
      return fd;
  }
  return -1;
}

bool widen_backlog(int port, int backlog) {
  bool widened = false;
  for (int fd = 0; fd < 4096; ++fd) {
    int listening = 0;
    socklen_t size = sizeof listening;
    if (::getsockopt(fd, SOL_SOCKET, SO_ACCEPTCONN, &listening, &size) != 0 || !listening) continue;
    sockaddr_storage local{};
    socklen_t local_size = sizeof local;
    if (::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &local_size) != 0) continue;
    std::string address;
    int local_port = 0;
    if (end_of(local, address, local_port) && local_port == port)
      widened = ::listen(fd, backlog) == 0 || widened;
  }
  return widened;
}

bool peer_closed(int fd) {
  char byte = 0;
  const ssize_t n = ::recv(fd, &byte, 1, MSG_PEEK | MSG_DONTWAIT);
  if (n > 0) return false;  // a next request, pipelined: still there
  if (n == 0) return true;  // end of file: the client closed its end
  return errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR;
}

}  // namespace quatray::serve
