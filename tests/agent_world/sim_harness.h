#pragma once
// Runs our agents against the embedded server in one thread: each cycle the server steps, then
// every agent reads its percept through its AgentPort, updates its world model and answers.
// Only the test looks at the server's truth; the agents see nothing but percepts.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agent/connection/agent_connection.h"
#include "agent/decide/agent_params.h"
#include "agent/world/world_estimator.h"
#include "sim/match_server.h"

namespace scorpius::agent {

struct SimPlayer {
  std::unique_ptr<protocol::AgentPort> port;
  std::unique_ptr<AgentConnection> conn;
  std::unique_ptr<WorldEstimator> world;
  // Called with the fresh world model once the handshake is done; fills the cycle's action.
  std::function<void(const WorldModel&, Action&)> decide;
};

class SimHarness {
 public:
  explicit SimHarness(std::uint64_t seed);

  SimPlayer& addPlayer(const std::string& team, int unum,
                       std::function<void(const WorldModel&, Action&)> decide);
  void cycle();                               // one server cycle and every agent's answer
  bool cyclesUntilReady(int maxCycles);       // runs until every agent finished its handshake
  void trainer(const std::string& commands);  // (ball ...), (agent ...), (playMode ...)

  [[nodiscard]] const sim::SimState& truth() const { return server_.state(); }
  [[nodiscard]] const sim::AgentBody* body(Side side, int unum) const;
  [[nodiscard]] const std::vector<sim::SimEvent>& events() const { return events_; }
  std::vector<SimPlayer>& players() { return players_; }
  AgentParams params;

 private:
  sim::MatchServer server_;
  std::vector<SimPlayer> players_;
  std::vector<sim::SimEvent> events_;  // everything since the start
};

}  // namespace scorpius::agent
