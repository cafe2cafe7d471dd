#pragma once
// A minimal blocking TCP client with SimSpark framing for the loopback gateway tests.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <optional>
#include <string>

#include "protocol/framing.h"

namespace scorpius::sim::testing {

class TcpClient {
 public:
  explicit TcpClient(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~TcpClient() { ::close(fd_); }
  TcpClient(const TcpClient&) = delete;
  TcpClient& operator=(const TcpClient&) = delete;

  [[nodiscard]] bool connected() const { return connected_; }
  bool sendRaw(const std::string& bytes) {
    return ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) ==
           static_cast<ssize_t>(bytes.size());
  }
  bool sendFrame(const std::string& payload) {
    std::string out;
    (void)protocol::appendFrame(out, payload);
    return sendRaw(out);
  }
  // The next payload, or nullopt on timeout or when the server closed the connection.
  std::optional<std::string> receive(int timeoutMs = 5000) {
    std::string payload;
    while (!frames_.pop(payload)) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, timeoutMs) <= 0) return std::nullopt;
      char buf[65536];
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) {
        closed_ = true;
        return std::nullopt;
      }
      (void)frames_.feed({buf, static_cast<std::size_t>(n)});
    }
    return payload;
  }
  [[nodiscard]] bool closedByServer() const { return closed_; }

 private:
  int fd_ = -1;
  bool connected_ = false;
  bool closed_ = false;
  protocol::FrameAssembler frames_{64u << 20, "test client"};
};

}  // namespace scorpius::sim::testing
