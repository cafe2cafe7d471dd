#pragma once
// AgentPort: the one message boundary between an agent and a server, whatever carries it. The
// team talks to the embedded match (in-process, no socket) and to a real rcssserver3d (TCP 3100,
// 4-byte framing) through this interface; agent/ never includes sim/ (DESIGN.md section 2).

#include <chrono>
#include <optional>
#include <string>
#include <string_view>

#include "soccer/result.h"

namespace scorpius::protocol {

class AgentPort {
 public:
  virtual ~AgentPort() = default;

  // Sends one effector message, e.g. "(drive 100 0 0)(syn)". Fails once the server has closed
  // the connection (refused, timed out or shut down); the error names the reason.
  virtual Status send(std::string_view effectors) = 0;

  // The next perceptor message. Blocks up to `timeout`; nullopt when nothing arrived in time.
  // An error means the connection is closed and no further message will come.
  virtual Result<std::optional<std::string>> receive(std::chrono::milliseconds timeout) = 0;

  // Closes this side; the server drops the agent at its next cycle.
  virtual void close() = 0;
};

}  // namespace scorpius::protocol
