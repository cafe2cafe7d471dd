#pragma once
// MatchServer: the embedded server's agent gateway. It owns the SimParams and SimState, accepts
// agents in-process (connectInProcess) and over TCP (listen, default 127.0.0.1:3100, 4-byte
// framing), and runs one cycle per runCycle(): collect effectors (in sync mode wait until every
// connected agent sent (syn), or the timeout), step(), send each agent its perceptor message.
// Bad input is counted in SimState::warnings and logged once per agent; a malformed, oversized
// or too deeply nested message, a flood or repeated sync timeouts disconnect that agent, never
// the match (limits: MatchServerConfig and SimParams::maxMessageBytes; docs/simulation.md).

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "protocol/agent_port.h"
#include "sim/agent_connection.h"
#include "sim/sim_state.h"
#include "sim/tcp_listener.h"

namespace scorpius::sim {

struct MatchServerConfig {
  bool syncMode = true;  // wait for (syn) from every agent (AgentSyncEffector)
  std::chrono::milliseconds syncTimeout{1000};  // per cycle, wall clock (gateway only)
  int maxMissedSyncs = 3;                       // consecutive timeouts before an agent is dropped
  std::size_t maxQueuedMessages = 64;           // more unprocessed messages than this is a flood
  // Designed: the deepest effector, (init (unum n)(teamname X)), nests 2 levels, so 8 leaves
  // room while a "((((((((..." bomb is refused by the reader before any tree is built.
  std::size_t maxNestingDepth = 8;
  // 22 players and a few spare (trainers, reconnects); later connections are refused at once.
  std::size_t maxConnections = 32;
  std::function<void(const std::string&)> log;  // one line per event; default: stderr
};

class MatchServer {
 public:
  MatchServer(SimParams params, std::uint64_t seed, MatchServerConfig config = {});
  ~MatchServer();
  MatchServer(const MatchServer&) = delete;
  MatchServer& operator=(const MatchServer&) = delete;

  // A new agent connected without a socket; the port is the agent's end.
  std::unique_ptr<protocol::AgentPort> connectInProcess();
  // Starts accepting TCP agents. Port 0 picks a free port (see tcpPort()).
  Status listen(const std::string& host = "127.0.0.1", std::uint16_t port = 3100);
  [[nodiscard]] std::uint16_t tcpPort() const { return listener_.port(); }

  // One cycle. The events of the step are returned (percepts already delivered); they live in
  // the server, whose next cycle writes over them (their storage is reused for the match).
  const StepEvents& runCycle();

  // Applies a command between cycles (trainer/monitor commands use this).
  SimState& mutableState() { return state_; }
  [[nodiscard]] const SimState& state() const { return state_; }
  [[nodiscard]] const SimParams& params() const { return params_; }
  [[nodiscard]] std::size_t connectedAgents() const;

 private:
  struct Parsed {  // one effector message, parsed when it arrived
    std::vector<protocol::Effector> effectors;
    bool syn = false;
  };
  struct Peer {
    std::unique_ptr<AgentConnection> conn;
    AgentSlot slot = 0;
    std::deque<ArrivedMessage> raw;  // arrived, not yet parsed
    std::deque<Parsed> inbox;
    int missedSyncs = 0;
    bool alive = true;
    std::string source;  // "<describe()> message": names the agent in parse errors
  };

  void acceptTcp();
  void pollPeers();
  bool allSynced() const;
  void waitForSync();
  std::span<const AgentCommand> takeCommands();
  void parseArrived(Peer& peer);
  bool parseOne(Peer& peer, const std::string& message);
  bool takeTyped(Peer& peer, std::vector<protocol::Effector>& commands);
  void takeMessages(Peer& peer, AgentCommand& out);
  void drop(Peer& peer, const std::string& why);
  void deliver(const StepEvents& events);
  void say(const std::string& line) const;

  SimParams params_;
  SimState state_;
  MatchServerConfig config_;
  std::shared_ptr<Doorbell> doorbell_;
  std::vector<Peer> peers_;
  TcpListener listener_;
  int nextInProcessId_ = 1;
  std::string scratch_;
  StepEvents events_;
  PerceptStorage perceptStorage_;
  std::vector<AgentCommand> commands_;  // this cycle's, see takeCommands
};

}  // namespace scorpius::sim
