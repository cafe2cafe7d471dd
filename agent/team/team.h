#pragma once
// Team: plays 1..11 players over the AgentPorts it is given, in one thread. Each step() reads
// whatever percept each player has (waiting at most config.pollTimeout per player), updates
// that player's world model, decides (PlayerBrain) and answers with its effectors and (syn).
// It never blocks longer than 11 x pollTimeout, so a caller can alternate it with an
// in-process server's cycles:  for (;;) { left.step(); right.step(); server.runCycle(); }
// Players are numbered by port order (unum 1 for the first port).

#include <memory>
#include <span>
#include <string>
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

// The three fuzzy engines of one asset folder (fuzzy/*.fll). Loading samples their lookup
// surfaces through fuzzylite (the pass-type surface alone is 121 x 49 inferences, about 0.2 s),
// and the surfaces are immutable afterwards, so a caller that creates several teams loads
// them once and every team takes clones: each clone owns its own fuzzylite engine (infer()
// mutates it) and shares the surfaces read-only through a shared_ptr to const.
struct TeamEngines {
  std::string assetDir;  // the folder they were loaded from; Team::create checks it
  StrategyEngine strategy;
  PassTypeEngine passType;
  PositioningEngine positioning;

  // Errors name the file, as loadPlayAssets' do.
  static Result<TeamEngines> load(const std::string& assetDir);
};

// The engines of every asset folder a caller plays from, each folder loaded on first use. The
// caller owns it and keeps it as long as it creates teams (an embedded match's setup, a
// tournament's matches); a team needs it only inside Team::create.
class TeamEngineCache {
 public:
  Result<const TeamEngines*> forDir(const std::string& assetDir);

 private:
  std::vector<std::unique_ptr<TeamEngines>> sets_;
};

class Team {
 public:
  // Loads the assets, creates one player per port (at most 11) and sends each its
  // (scene ...). Errors: a bad asset file (named), no ports, more than 11.
  static Result<std::unique_ptr<Team>> create(
      TeamConfig config, std::vector<std::unique_ptr<protocol::AgentPort>> ports);
  // The same with engines loaded by the caller (clones of them, see TeamEngines); they must
  // come from config.assetDir (an error names both folders otherwise). The players play
  // exactly as with the first form: the clones' surfaces are the same samples.
  static Result<std::unique_ptr<Team>> create(
      TeamConfig config, std::vector<std::unique_ptr<protocol::AgentPort>> ports,
      const TeamEngines& engines);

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
  // Both create()s: engines nullptr loads the team's own.
  static Result<std::unique_ptr<Team>> createWith(
      TeamConfig config, std::vector<std::unique_ptr<protocol::AgentPort>> ports,
      const TeamEngines* engines);
  Status stepPlayer(std::size_t i);

  TeamConfig config_;
  PlayAssets assets_;  // the brains hold references: Team is never moved (unique_ptr)
  std::vector<Player> players_;
  std::vector<DecisionTrace> traces_;
  std::uint64_t decisions_ = 0;
};

}  // namespace scorpius::agent
