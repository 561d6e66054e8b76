#pragma once
// Noticing that the client of a request went away while it is being answered, so that
// its render stops. cpp-httplib 0.11 does not hand a handler its socket, so the socket
// is found by its two ends (the request's remote address and port, and local port).

#include <string>

namespace quatray::serve {

/// The connected TCP socket whose peer is remote_addr:remote_port and whose local port
/// is local_port; -1 when there is none.
int connection_socket(const std::string& remote_addr, int remote_port, int local_port);

/// Raises the listen backlog of this process's listening TCP socket on `port` to
/// `backlog` (listen() again on a listening socket changes only that). cpp-httplib 0.11
/// listens with a backlog of 5, so a burst of connections (twenty tabs dragging) overflows
/// the accept queue and some see their request dropped. False when there is none.
bool widen_backlog(int port, int backlog);

/// True when the peer of socket `fd` has closed its end (or the connection broke): a
/// peek reads end of file or fails with something other than "nothing yet".
bool peer_closed(int fd);

}  // namespace quatray::serve
