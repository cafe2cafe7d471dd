// The monitor gateway (monitor_gateway.h).

#include "sim/monitor_gateway.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <iostream>

#include "protocol/framing.h"
#include "protocol/monitor_encoder.h"
#include "sim/monitor_view.h"
#include "sim/trainer_commands.h"

namespace scorpius::sim {
namespace {

constexpr std::size_t kMaxPendingBytes = 8u << 20;  // a monitor this far behind is dropped

struct Client {
  int fd = -1;
  std::string peer;
  protocol::FrameAssembler commands;
  protocol::MonitorEncoder encoder;
  std::string pending;
  bool alive = true;
};

}  // namespace

struct MonitorGateway::Impl {
  MonitorGatewayConfig config;
  int listenFd = -1;
  std::uint16_t port = 0;
  std::vector<std::unique_ptr<Client>> clients;

  void say(const std::string& line) const {
    if (config.log) {
      config.log("monitor gateway: " + line);
    } else {
      std::cerr << "monitor gateway: " << line << '\n';
    }
  }

  void drop(Client& c, const std::string& why) {
    if (!c.alive) return;
    say("monitor " + c.peer + " disconnected: " + why);
    ::close(c.fd);
    c.alive = false;
  }

  void accept() {
    for (;;) {
      sockaddr_in peer{};
      socklen_t len = sizeof peer;
      const int fd = ::accept(listenFd, reinterpret_cast<sockaddr*>(&peer), &len);
      if (fd < 0) return;
      ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
      const int one = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
      char ip[INET_ADDRSTRLEN] = {};
      ::inet_ntop(AF_INET, &peer.sin_addr, ip, sizeof ip);
      const std::string name = std::string(ip) + ":" + std::to_string(ntohs(peer.sin_port));
      clients.push_back(std::unique_ptr<Client>(
          new Client{fd,
                     name,
                     protocol::FrameAssembler(config.maxCommandBytes, "monitor " + name),
                     protocol::MonitorEncoder(),
                     {},
                     true}));
      say("monitor connected: " + name);
    }
  }

  void readCommands(const SimParams& p, SimState& s, Client& c, std::vector<SimEvent>& events) {
    char buf[4096];
    for (;;) {
      const ssize_t n = ::recv(c.fd, buf, sizeof buf, MSG_DONTWAIT);
      if (n > 0) {
        if (auto st = c.commands.feed({buf, static_cast<std::size_t>(n)}); !st) {
          return drop(c, st.error().message);
        }
        continue;
      }
      if (n == 0) return drop(c, "the peer closed the connection");
      if (errno == EINTR) continue;
      if (errno == EAGAIN || errno == EWOULDBLOCK) break;
      return drop(c, "recv failed");
    }
    std::string command;
    while (c.commands.pop(command)) {
      auto r = applyTrainerCommands(p, s, command, events, "monitor " + c.peer);
      if (!r) {
        say(r.error().message);
      } else if (r->fullStateRequested) {
        c.encoder.requestFullState();
      }
    }
  }

  void flush(Client& c) {
    while (!c.pending.empty()) {
      const ssize_t n =
          ::send(c.fd, c.pending.data(), c.pending.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
      if (n > 0) {
        c.pending.erase(0, static_cast<std::size_t>(n));
      } else if (n < 0 && errno == EINTR) {
        continue;
      } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
        break;
      } else {
        return drop(c, "send failed");
      }
    }
    if (c.pending.size() > kMaxPendingBytes) drop(c, "the monitor does not read its stream");
  }
};

MonitorGateway::MonitorGateway(MonitorGatewayConfig config) : impl_(std::make_unique<Impl>()) {
  impl_->config = std::move(config);
}

MonitorGateway::~MonitorGateway() {
  for (auto& c : impl_->clients) {
    if (c->alive) ::close(c->fd);
  }
  if (impl_->listenFd >= 0) ::close(impl_->listenFd);
}

Status MonitorGateway::listen(const std::string& host, std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return Error{"monitor gateway: socket() failed"};
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (::inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
    ::close(fd);
    return Error{"monitor gateway: " + host + ": not an IPv4 address"};
  }
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd, 8) != 0) {
    ::close(fd);
    return Error{"monitor gateway: " + host + ":" + std::to_string(port) + ": cannot listen"};
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  impl_->port = ntohs(addr.sin_port);
  impl_->listenFd = fd;
  return Ok{};
}

std::uint16_t MonitorGateway::port() const {
  return impl_->port;
}

void MonitorGateway::update(const SimParams& params, SimState& state,
                            std::vector<SimEvent>& events) {
  Impl& m = *impl_;
  if (m.listenFd >= 0) m.accept();
  for (auto& c : m.clients) {
    if (c->alive) m.readCommands(params, state, *c, events);
  }
  const bool due = state.cycle % std::max(1, m.config.stepCycles) == 0;
  if (due && !m.clients.empty()) {
    const protocol::MonitorScene scene = monitorSceneOf(params, state);
    for (auto& c : m.clients) {
      if (!c->alive) continue;
      (void)protocol::appendFrame(c->pending, c->encoder.encode(scene));
      m.flush(*c);
    }
  }
  m.clients.erase(
      std::remove_if(m.clients.begin(), m.clients.end(), [](const auto& c) { return !c->alive; }),
      m.clients.end());
}

std::size_t MonitorGateway::clients() const {
  return impl_->clients.size();
}

}  // namespace scorpius::sim
