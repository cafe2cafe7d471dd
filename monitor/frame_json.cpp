#include "monitor/frame_json.h"

#include <cmath>
#include <numbers>

#include <nlohmann/json.hpp>

namespace scorpius::cli {
namespace {

// Millimetre precision keeps lines short and diffs readable; the wire carries ~6 digits.
double round3(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

nlohmann::json vec3(const Eigen::Vector3d& v) {
  return nlohmann::json::array({round3(v.x()), round3(v.y()), round3(v.z())});
}

nlohmann::json playerJson(const Player& p) {
  return {
      {"side", std::string(sideName(p.id.side))},
      {"unum", p.id.unum},
      {"kind", p.kind == BodyKind::Nao ? "nao" : "sphere"},
      {"type", p.robotType},
      {"pos", vec3(p.pos_m)},
      {"heading_deg", round3(p.heading_rad * 180.0 / std::numbers::pi)},
  };
}

}  // namespace

std::string frameToJsonLine(const Frame& frame) {
  nlohmann::json players = nlohmann::json::array();
  for (const Player& p : frame.players) players.push_back(playerJson(p));
  const GameState& g = frame.game;
  const nlohmann::json line = {
      {"index", frame.index},
      {"time", round3(g.time_s)},
      {"half", g.half},
      {"play_mode", std::string(playModeName(g.playMode))},
      {"score_left", g.scoreLeft},
      {"score_right", g.scoreRight},
      {"team_left", g.teamLeft},
      {"team_right", g.teamRight},
      {"ball", vec3(frame.ball.pos_m)},
      {"players", players},
  };
  return line.dump();
}

}  // namespace scorpius::cli
