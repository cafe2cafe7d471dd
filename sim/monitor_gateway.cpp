// The monitor gateway (monitor_gateway.h).

#include "sim/monitor_gateway.h"

#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <iostream>

#include "protocol/framing.h"
#include "protocol/monitor_encoder.h"
#include "sim/monitor_view.h"
#include "sim/tcp_listener.h"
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
  TcpListener listener;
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
    while (auto socket = listener.accept()) {
      const std::string& name = socket->peer;
      clients.push_back(std::unique_ptr<Client>(
          new Client{socket->fd,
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
}

Status MonitorGateway::listen(const std::string& host, std::uint16_t port) {
  return impl_->listener.listen(host, port, "monitor gateway");
}

std::uint16_t MonitorGateway::port() const {
  return impl_->listener.port();
}

void MonitorGateway::update(const SimParams& params, SimState& state,
                            std::vector<SimEvent>& events) {
  Impl& m = *impl_;
  m.accept();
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
