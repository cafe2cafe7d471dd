#pragma once
// AgentConnection: one player's session with a server through protocol::AgentPort (in-process
// or TCP 3100, the agent never knows which). It runs the handshake (simspark-protocols.md §4.2:
// scene, then init, then wait for the GS that names our unum and side), parses every
// perceptor message into protocol::Percept, and in sync mode ends every message with (syn).
// Non-blocking by design: poll() returns at most one percept, so one thread can serve 11
// connections (or a test can interleave them with an in-process server's cycles).

#include <chrono>
#include <optional>
#include <string>
#include <utility>

#include "agent/skills/action.h"
#include "protocol/agent_perceptors.h"
#include "protocol/agent_port.h"
#include "soccer/result.h"
#include "soccer/side.h"

namespace scorpius::agent {

struct ConnectionConfig {
  std::string scene = "rsg/agent/sphere.rsg";  // the sphere body's scene (server profile)
  int robotType = -1;                          // -1: not sent
  std::string teamName = "Scorpius";
  int unum = 0;          // 0: the server picks
  bool syncMode = true;  // end every message with (syn)
};

struct Polled {
  protocol::Percept percept;
  bool yourTurn = false;  // handshake done: the caller must answer with send() once
};

class AgentConnection {
 public:
  AgentConnection(protocol::AgentPort& port, ConnectionConfig config);

  Status start();  // sends (scene ...)
  // Receives and parses one perceptor message; during the handshake answers it itself.
  // nullopt when nothing arrived within timeout. Errors: the port closed or a bad message
  // ("<team> #<unum>: perceptor message: byte N: ...").
  Result<std::optional<Polled>> poll(std::chrono::milliseconds timeout);
  Status send(const Action& action);
  // Hands a polled percept back once it has been read, so the port can reuse its storage.
  void recycle(protocol::Percept&& spent) { port_.recycle(std::move(spent)); }

  [[nodiscard]] bool ready() const { return phase_ == Phase::Ready; }
  [[nodiscard]] PlayerId id() const { return id_; }
  [[nodiscard]] const ConnectionConfig& config() const { return config_; }

 private:
  enum class Phase { Idle, SceneSent, InitSent, Ready };
  Status sendText(std::string text);

  protocol::AgentPort& port_;
  ConnectionConfig config_;
  std::string who_;            // "<team> #<unum>", for errors
  std::string perceptSource_;  // names the percepts in parse errors (built once, not per cycle)
  Phase phase_ = Phase::Idle;
  PlayerId id_;
};

}  // namespace scorpius::agent
