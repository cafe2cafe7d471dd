#pragma once
// TcpListener: a non-blocking listening IPv4 socket and its accept loop, shared by the agent
// gateway (TCP 3100) and the monitor gateway (TCP 3200). Accepted sockets are non-blocking with
// TCP_NODELAY, because both gateways write small frames every cycle and must never block.

#include <cstdint>
#include <optional>
#include <string>

#include "soccer/result.h"

namespace scorpius::sim {

struct AcceptedSocket {
  int fd = -1;
  std::string peer;  // "127.0.0.1:51234"
};

class TcpListener {
 public:
  TcpListener() = default;
  ~TcpListener();
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;

  // Binds host:port (an IPv4 address; port 0 picks a free one). `what` names the gateway in
  // the error: "agent gateway: 0.0.0.0:3100: cannot listen".
  Status listen(const std::string& host, std::uint16_t port, const std::string& what);
  // The next pending connection, or nullopt when none is waiting (or not listening).
  std::optional<AcceptedSocket> accept();

  [[nodiscard]] bool listening() const { return fd_ >= 0; }
  [[nodiscard]] int fd() const { return fd_; }
  [[nodiscard]] std::uint16_t port() const { return port_; }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

}  // namespace scorpius::sim
