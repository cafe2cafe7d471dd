#pragma once
// Team: plays 1..11 players over the AgentPorts it is given, in one thread. Each step() reads
// whatever percept each player has (waiting at most config.pollTimeout per player), updates
// that player's world model, decides (PlayerBrain) and answers with its effectors and (syn).
// It never blocks longer than 11 x pollTimeout, so a caller can alternate it with an
// in-process server's cycles:  for (;;) { left.step(); right.step(); server.runCycle(); }
// Players are numbered by port order (unum 1 for the first port).

#include <memory>
#include <span>
#include <vector>

#include "agent/connection/agent_connection.h"
#include "agent/play/play_assets.h"
#include "agent/play/player_brain.h"
#include "agent/team/team_config.h"
#include "agent/world/world_estimator.h"
#include "protocol/agent_port.h"
#include "soccer/decision_trace.h"
#include "soccer/result.h"

namespace scorpius::agent {

class Team {
 public:
  // Loads the assets, creates one player per port (at most 11) and sends each its
  // (scene ...). Errors: a bad asset file (named), no ports, more than 11.
  static Result<std::unique_ptr<Team>> create(
      TeamConfig config, std::vector<std::unique_ptr<protocol::AgentPort>> ports);

  // One cycle for every player. An error names the player (port closed, bad percept, the
  // server gave the other side than config.hint).
  Status step();

  // Each player's trace of the last cycle it decided in (index = port order).
  [[nodiscard]] std::span<const DecisionTrace> traces() const { return traces_; }
  [[nodiscard]] const TeamConfig& config() const { return config_; }
  [[nodiscard]] Side side() const;   // Unknown until a player finished its handshake
  [[nodiscard]] bool ready() const;  // every player finished its handshake
  [[nodiscard]] std::size_t size() const { return players_.size(); }
  [[nodiscard]] const WorldModel& worldOf(std::size_t i) const;
  [[nodiscard]] std::uint64_t decisions() const { return decisions_; }

 private:
  struct Player {
    std::unique_ptr<protocol::AgentPort> port;
    std::unique_ptr<AgentConnection> conn;
    std::unique_ptr<WorldEstimator> world;
    std::unique_ptr<PlayerBrain> brain;
  };

  Team(TeamConfig config, PlayAssets assets);
  Status stepPlayer(std::size_t i);

  TeamConfig config_;
  PlayAssets assets_;  // the brains hold references: Team is never moved (unique_ptr)
  std::vector<Player> players_;
  std::vector<DecisionTrace> traces_;
  std::uint64_t decisions_ = 0;
};

}  // namespace scorpius::agent
