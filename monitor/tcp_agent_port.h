#pragma once
// TcpAgentPort: protocol::AgentPort over TCP (an rcssserver3d or `scorpius serve` on port 3100),
// with SimSpark's 4-byte length framing. Every wait is bounded (connect, send and receive take
// timeouts), so a server that vanishes or goes silent ends in an error naming host:port, never
// in a hang. Lives in monitor/: the composition root owns the sockets, agent/ only sees the port.

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "monitor/tcp_connection.h"
#include "protocol/agent_port.h"
#include "protocol/framing.h"

namespace scorpius::cli {

class TcpAgentPort final : public protocol::AgentPort {
 public:
  // Not connected yet: messages sent before open() are queued and go out on flushQueued().
  // A team can so be created (scene messages written) before the server sees any socket.
  explicit TcpAgentPort(Endpoint endpoint, std::size_t maxMessageBytes = kMaxPerceptBytes);
  // Connected now; nothing queued.
  static Result<std::unique_ptr<TcpAgentPort>> connect(const Endpoint& endpoint,
                                                       std::chrono::milliseconds timeout);

  // Connects; queued messages stay queued until flushQueued().
  Status open(std::chrono::milliseconds timeout);
  Status flushQueued();

  Status send(std::string_view effectors) override;
  Result<std::optional<std::string>> receive(std::chrono::milliseconds timeout) override;
  void close() override;

  [[nodiscard]] const Endpoint& endpoint() const { return endpoint_; }
  [[nodiscard]] bool isOpen() const { return connection_.isOpen(); }

  // Lockstep for `match --connect`: receive() hands out at most `messages` more perceptor
  // messages and then reports nothing at once. A fast server sends cycle t+1 while the team is
  // still stepping the last players of cycle t; without the gate some players would decide on
  // t+1 inside the same Team::step() and their cycle-t traces would never be counted.
  void allowMessages(std::size_t messages) { allowance_ = messages; }
  [[nodiscard]] bool allowanceUsed() const { return allowance_ && *allowance_ == 0; }

  // rcssserver3d's perceptor messages are a few KiB; anything near this is a broken stream.
  static constexpr std::size_t kMaxPerceptBytes = std::size_t{1} << 20;

 private:
  std::optional<std::string> handOut(std::string payload);

  Endpoint endpoint_;
  TcpConnection connection_;
  protocol::FrameAssembler frames_;
  std::vector<std::string> queued_;  // framed messages waiting for open()
  std::vector<char> buffer_;
  bool closed_ = false;
  std::string failure_;                   // why the stream ended; every later call repeats it
  std::optional<std::size_t> allowance_;  // messages receive() may still hand out; none: any
};

// `count` ports to one server, connected one after the other in order (the server numbers its
// agents in accept order). The error names the port that failed.
Result<std::vector<std::unique_ptr<protocol::AgentPort>>> connectAgentPorts(
    const Endpoint& endpoint, std::size_t count, std::chrono::milliseconds timeout);

}  // namespace scorpius::cli
