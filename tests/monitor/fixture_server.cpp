#include "fixture_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>

#include "protocol/framing.h"

namespace scorpius::test {
namespace {

int listenOn(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd, 4) != 0) {
    ::close(fd);
    throw std::runtime_error("fixture server: cannot listen on 127.0.0.1");
  }
  return fd;
}

int boundPort(int fd) {
  sockaddr_in addr{};
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  return ntohs(addr.sin_port);
}

void sendAll(int fd, const std::string& bytes) {
  std::size_t off = 0;
  while (off < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + off, bytes.size() - off, MSG_NOSIGNAL);
    if (n <= 0) return;
    off += static_cast<std::size_t>(n);
  }
}

}  // namespace

void FixtureServer::collect(int client, int wait_ms) {
  char buf[4096];
  while (true) {  // what the client sent (monitor commands), waiting at most wait_ms
    pollfd c{client, POLLIN, 0};
    if (::poll(&c, 1, wait_ms) <= 0) break;
    const ssize_t n = ::recv(client, buf, sizeof buf, 0);
    if (n <= 0) break;
    received_.append(buf, static_cast<std::size_t>(n));
    wait_ms = 0;
  }
}

FixtureServer::FixtureServer() : listenFd_(listenOn(0)), port_(boundPort(listenFd_)) {}

FixtureServer::~FixtureServer() {
  join();
  if (listenFd_ >= 0) ::close(listenFd_);
}

void FixtureServer::serve(std::vector<ServerSession> sessions) {
  thread_ = std::thread([this, sessions = std::move(sessions)] {
    for (std::size_t i = 0; i < sessions.size(); ++i) {
      if (listenFd_ < 0) listenFd_ = listenOn(port_);
      runSession(sessions[i]);
      if (listenFd_ >= 0) ::close(listenFd_);  // no client came: runSession kept it open
      listenFd_ = -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(sessions[i].gapBeforeReturn_ms));
    }
  });
}

void FixtureServer::join() {
  if (thread_.joinable()) thread_.join();
}

std::string FixtureServer::received() const {
  return received_;
}

void FixtureServer::runSession(const ServerSession& s) {
  pollfd p{listenFd_, POLLIN, 0};
  if (::poll(&p, 1, 10000) <= 0) return;  // no client within 10 s: the test fails on its own
  const int client = ::accept(listenFd_, nullptr, nullptr);
  if (client < 0) return;
  // One client per session: the port closes now, so a client that reconnects while this
  // session is ending is refused instead of landing in the backlog of a listener that is about
  // to close (which it would count as one more connect, then see reset).
  ::close(listenFd_);
  listenFd_ = -1;
  for (const std::string& payload : s.payloads) {
    std::string framed;
    (void)protocol::appendFrame(framed, payload);
    sendAll(client, framed);
    collect(client, 0);
  }
  collect(client, 300);  // the client's commands may still be on their way
  if (s.cutLastAfterBytes > 0) {
    std::string framed;
    (void)protocol::appendFrame(framed, s.cutPayload);
    sendAll(client, framed.substr(0, s.cutLastAfterBytes));
  }
  ::shutdown(client, SHUT_RDWR);
  ::close(client);
}

}  // namespace scorpius::test
