#pragma once
// AgentPort: the one message boundary between an agent and a server, whatever carries it. The
// team talks to the embedded match (in-process, no socket) and to a real rcssserver3d (TCP 3100,
// 4-byte framing) through this interface; agent/ never includes sim/ (DESIGN.md section 2).

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/agent_effectors.h"
#include "protocol/agent_perceptors.h"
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

  // The same two as messages rather than text: what send(writeEffectors(commands)) sends and
  // what parsePercept(receive(...)) reads, bit for bit. These defaults are exactly that; a port
  // whose other end is in this process hands the messages across without the text
  // (wire_image.h), which is the same match at a third of the cost.
  virtual Status sendEffectors(std::vector<Effector> commands);
  virtual Result<std::optional<Percept>> receivePercept(std::chrono::milliseconds timeout,
                                                        std::string_view source);
  // Gives back a percept the caller is done with, so a port that hands percepts across can
  // write a later one into its lists and strings instead of allocating new ones. The default
  // drops it.
  virtual void recycle(Percept&& spent) { (void)spent; }
};

}  // namespace scorpius::protocol
