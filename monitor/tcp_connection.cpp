#include "monitor/tcp_connection.h"

#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fcntl.h>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <memory>

namespace scorpius::cli {
namespace {

Error socketError(const Endpoint& ep, std::string_view what, int err) {
  return Error{ep.str() + ": " + std::string(what) + ": " + std::strerror(err)};
}

// Waits for a non-blocking connect to finish; returns 0 or the errno that ended it.
int awaitConnect(int fd, std::chrono::milliseconds timeout) {
  pollfd p{fd, POLLOUT, 0};
  const int n = ::poll(&p, 1, static_cast<int>(timeout.count()));
  if (n == 0) return ETIMEDOUT;
  if (n < 0) return errno;
  int err = 0;
  socklen_t len = sizeof err;
  ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len);
  return err;
}

}  // namespace

Result<Endpoint> parseEndpoint(std::string_view text, std::string_view what) {
  const std::string where = std::string(what) + " '" + std::string(text) + "'";
  const std::size_t colon = text.rfind(':');
  if (colon == std::string_view::npos || colon == 0 || colon + 1 == text.size()) {
    return Error{where + ": expected HOST:PORT"};
  }
  std::string host(text.substr(0, colon));
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') {
    host = host.substr(1, host.size() - 2);
  }
  int port = 0;
  const std::string_view digits = text.substr(colon + 1);
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), port);
  if (ec != std::errc{} || end != digits.data() + digits.size() || port <= 0 || port > 65535) {
    return Error{where + ": port must be 1..65535"};
  }
  return Endpoint{std::move(host), port};
}

TcpConnection::TcpConnection(TcpConnection&& other) noexcept
    : fd_(other.fd_), endpoint_(std::move(other.endpoint_)) {
  other.fd_ = -1;
}

TcpConnection& TcpConnection::operator=(TcpConnection&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = other.fd_;
    endpoint_ = std::move(other.endpoint_);
    other.fd_ = -1;
  }
  return *this;
}

TcpConnection::~TcpConnection() {
  close();
}

void TcpConnection::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Result<TcpConnection> TcpConnection::connect(const Endpoint& endpoint,
                                             std::chrono::milliseconds timeout) {
  if (endpoint.port <= 0 || endpoint.port > 65535) {
    return Error{endpoint.str() + ": port must be 1..65535"};
  }
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(endpoint.port);
  if (int rc = ::getaddrinfo(endpoint.host.c_str(), port.c_str(), &hints, &found); rc != 0) {
    return Error{endpoint.str() + ": cannot resolve host: " + ::gai_strerror(rc)};
  }
  std::unique_ptr<addrinfo, decltype(&::freeaddrinfo)> list(found, ::freeaddrinfo);
  int lastErr = ECONNREFUSED;
  for (addrinfo* ai = list.get(); ai != nullptr; ai = ai->ai_next) {
    const int fd =
        ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0) {
      lastErr = errno;
      continue;
    }
    int err = ::connect(fd, ai->ai_addr, ai->ai_addrlen) == 0 ? 0 : errno;
    if (err == EINPROGRESS) err = awaitConnect(fd, timeout);
    if (err == 0) {
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      return TcpConnection(fd, endpoint);
    }
    lastErr = err;
    ::close(fd);
  }
  return socketError(endpoint, "cannot connect", lastErr);
}

Result<std::size_t> TcpConnection::receive(char* buffer, std::size_t capacity,
                                           std::chrono::milliseconds timeout) {
  if (fd_ < 0) return Error{endpoint_.str() + ": connection is closed"};
  pollfd p{fd_, POLLIN, 0};
  const int n = ::poll(&p, 1, static_cast<int>(timeout.count()));
  if (n == 0) return std::size_t{0};
  if (n < 0) return socketError(endpoint_, "poll failed", errno);
  const ssize_t got = ::recv(fd_, buffer, capacity, 0);
  if (got > 0) return static_cast<std::size_t>(got);
  if (got < 0 && (errno == EAGAIN || errno == EINTR)) return std::size_t{0};
  const int err = got == 0 ? 0 : errno;
  close();
  if (err == 0) return Error{endpoint_.str() + ": server closed the connection"};
  return socketError(endpoint_, "receive failed", err);
}

Status TcpConnection::sendAll(std::string_view bytes) {
  while (!bytes.empty()) {
    if (fd_ < 0) return Error{endpoint_.str() + ": connection is closed"};
    pollfd p{fd_, POLLOUT, 0};
    if (::poll(&p, 1, 5000) <= 0) return Error{endpoint_.str() + ": send timed out"};
    const ssize_t sent = ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (sent < 0) {
      if (errno == EAGAIN || errno == EINTR) continue;
      const int err = errno;
      close();
      return socketError(endpoint_, "send failed", err);
    }
    bytes.remove_prefix(static_cast<std::size_t>(sent));
  }
  return Ok{};
}

}  // namespace scorpius::cli
