#pragma once
// The server side of one agent connection, whatever carries it: in-process (a pair of queues
// behind protocol::AgentPort) or TCP (4-byte framing). MatchServer polls these; it never blocks
// on one of them.

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "protocol/agent_effectors.h"
#include "protocol/agent_perceptors.h"
#include "protocol/agent_port.h"
#include "protocol/framing.h"

namespace scorpius::sim {

// Rung by in-process agents when they send, so a waiting server wakes without polling.
class Doorbell {
 public:
  void ring();
  // Waits until rung after `seen` or the timeout; returns the current count.
  std::uint64_t waitFor(std::uint64_t seen, std::chrono::milliseconds timeout);
  std::uint64_t count();

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t count_ = 0;
};

// One effector message as it arrived: its text, or from an in-process agent that sent
// messages rather than text (AgentPort::sendEffectors) the commands themselves.
struct ArrivedMessage {
  std::string text;
  std::vector<protocol::Effector> commands;
  bool typed = false;  // `commands` holds the message, `text` is empty
};

class AgentConnection {
 public:
  virtual ~AgentConnection() = default;
  // Moves every whole message that arrived into `inbox`. False once the peer has gone or the
  // stream broke (the reason is in closeReason()).
  virtual bool poll(std::deque<ArrivedMessage>& inbox) = 0;
  // Queues one perceptor message; false when the connection is gone.
  virtual bool deliver(const std::string& message) = 0;
  // Queues one percept: by default its text (written into `scratch`, which the caller keeps
  // between calls); an in-process connection hands the percept itself to the agent's port.
  virtual bool deliverPercept(const protocol::Percept& percept, std::string& scratch);
  virtual void close(const std::string& reason) = 0;
  [[nodiscard]] virtual std::string describe() const = 0;  // "in-process #3", "tcp 127.0.0.1:5123"
  [[nodiscard]] virtual int socket() const { return -1; }  // for poll(2); -1 when in-process
  [[nodiscard]] const std::string& closeReason() const { return closeReason_; }
  // True when the stream broke on a frame longer than the message cap.
  [[nodiscard]] bool oversized() const { return oversized_; }

 protected:
  std::string closeReason_;
  bool oversized_ = false;
};

// A connected in-process pair: the server keeps the connection, the agent gets the port.
struct InProcessPair {
  std::unique_ptr<AgentConnection> server;
  std::unique_ptr<protocol::AgentPort> agent;
};
InProcessPair makeInProcessPair(std::shared_ptr<Doorbell> doorbell, int id,
                                std::size_t maxMessageBytes);

// Takes ownership of a connected, non-blocking TCP socket.
std::unique_ptr<AgentConnection> makeTcpConnection(int fd, std::string peer,
                                                   std::size_t maxMessageBytes);

}  // namespace scorpius::sim
