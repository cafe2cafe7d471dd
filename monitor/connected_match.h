#pragma once
// ConnectedMatch: `scorpius match --connect HOST:PORT`. Both teams play in this process, as in
// the embedded match, but over 22 TCP agent connections to a running server (`scorpius serve`
// or an rcssserver3d in sync mode). Against `scorpius serve --seed N` it reproduces the
// embedded match of seed N cycle for cycle, which holds because:
//  * the 22 sockets connect in the embedded match's order (left 1..11, right 1..11) before any
//    of them sends, so the server numbers them as connectInProcess does and sees every scene
//    in the same cycle;
//  * serve keeps its clock at cycle 0 until the first agent arrives;
//  * in sync mode the server steps only when every agent has answered, and each step() here
//    hands every player exactly one more perceptor message (TcpAgentPort::allowMessages holds
//    back a message of the next cycle that a fast server sent while the team was still
//    stepping), which is exactly the embedded match's left.step(); right.step(); runCycle()
//    rhythm.
// What a client can know is reported: score, game time, cycles and the strategy shares (from
// our own traces), equal to the embedded match's to the last bit, and the trace file, equal
// byte for byte. Kicks, shots, passes and possession are counted from server events (touches,
// the last touch) that are not on the agent wire; `serve --log` records the match, and its log
// starts with the embedded match's log byte for byte (tests/monitor/team_tcp_test.cpp).

#include <chrono>
#include <iosfwd>
#include <memory>
#include <optional>

#include "agent/team/team.h"
#include "monitor/embedded_match.h"
#include "monitor/match_stats.h"
#include "monitor/tcp_connection.h"
#include "monitor/team_outputs.h"

namespace scorpius::cli {

struct ConnectOptions {
  Endpoint server{"127.0.0.1", 3100};
  std::chrono::milliseconds connectTimeout{5000};
  std::chrono::milliseconds silence{10000};  // no percept for this long: the server is gone
};

class ConnectedMatch {
 public:
  // config.params gives the cycle length; config.logPath must be empty (the server logs).
  static Result<std::unique_ptr<ConnectedMatch>> create(const MatchConfig& config,
                                                        const ConnectOptions& options);
  // One server cycle: returns once every player answered one more percept.
  Status step();
  [[nodiscard]] bool finished() const { return finished_; }
  Status close();

  [[nodiscard]] double gameTime_s() const;
  [[nodiscard]] std::uint64_t cycles() const { return cycles_; }
  [[nodiscard]] const TeamStats& stats(Side side) const;
  [[nodiscard]] const agent::Team& team(Side side) const;
  [[nodiscard]] const Endpoint& server() const { return options_.server; }
  [[nodiscard]] const TeamOutputs& outputs() const { return *outputs_; }

 private:
  ConnectedMatch(const MatchConfig& config, const ConnectOptions& options)
      : config_(config), options_(options) {}
  Status connectAll(std::vector<class TcpAgentPort*>& ports);
  [[nodiscard]] std::size_t waitingPlayers() const;
  Status record();

  MatchConfig config_;
  ConnectOptions options_;
  std::unique_ptr<agent::Team> left_;
  std::unique_ptr<agent::Team> right_;
  std::vector<class TcpAgentPort*> ports_;  // owned by the teams, in connection order
  std::optional<TeamOutputs> outputs_;
  TeamStats leftStats_;
  TeamStats rightStats_;
  std::int64_t gameCycles_ = 0;
  std::uint64_t cycles_ = 0;
  bool finished_ = false;
};

void printConnectedSummary(const ConnectedMatch& match, std::uint64_t seed, std::ostream& out);
std::string connectedResultJson(const ConnectedMatch& match, std::uint64_t seed);

}  // namespace scorpius::cli
