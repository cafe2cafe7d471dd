#pragma once
// The predicate list that opens every monitor message (simspark-protocols.md section 3.6):
// environment predicates and play_modes in full states, `time` in every message, the rest of
// the game state only when it changes. A monitor keeps this state itself across deltas.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/sexpr_reader.h"
#include "soccer/field_geometry.h"
#include "soccer/game_state.h"
#include "soccer/result.h"
#include "soccer/side.h"

namespace scorpius::protocol {

// Environment predicates that are rules rather than geometry; defaults are rcssserver3d 0.7.3's
// (naosoccersim.rb, as sent in every full state of the fixtures).
struct RuleParameters {
  double waitBeforeKickOff_s = 30.0;      // WaitBeforeKickOff
  double goalPauseTime_s = 3.0;           // RuleGoalPauseTime
  double kickInPauseTime_s = 1.0;         // RuleKickInPauseTime
  double halfTime_s = 300.0;              // RuleHalfTime
  double passModeMinOppBallDist_m = 1.0;  // PassModeMinOppBallDist
  double passModeDuration_s = 4.0;        // PassModeDuration
};

// (foul <index> <type> <team 1=left|2=right> <unum>), section 6.3.
struct FoulEvent {
  int index = 0;
  int type = 0;
  Side side = Side::Unknown;
  int unum = 0;
  std::uint64_t message = 0;  // monitor message index it arrived in
};

struct MonitorState {
  FieldGeometry field;
  RuleParameters rules;
  std::vector<std::string> playModeNames;  // as last received in play_modes
  GameState game;
  std::optional<FoulEvent> lastFoul;
  double passModeScoreWaitLeft_s = 0.0;
  double passModeScoreWaitRight_s = 0.0;
  bool environmentSeen = false;         // a full state's environment predicates arrived
  std::uint64_t unknownPredicates = 0;  // skipped and counted, never fatal
};

// One environment predicate: the wire name and where its value lives. The order is the
// server's, and the encoder writes them in this order.
struct EnvironmentPredicate {
  std::string_view name;
  double FieldGeometry::*field = nullptr;
  double RuleParameters::*rule = nullptr;
};

inline constexpr std::array<EnvironmentPredicate, 17> kEnvironmentPredicates = {{
    {"FieldLength", &FieldGeometry::length_m, nullptr},
    {"FieldWidth", &FieldGeometry::width_m, nullptr},
    {"FieldHeight", &FieldGeometry::height_m, nullptr},
    {"GoalWidth", &FieldGeometry::goalWidth_m, nullptr},
    {"GoalDepth", &FieldGeometry::goalDepth_m, nullptr},
    {"GoalHeight", &FieldGeometry::goalHeight_m, nullptr},
    {"BorderSize", &FieldGeometry::borderSize_m, nullptr},
    {"FreeKickDistance", &FieldGeometry::freeKickDistance_m, nullptr},
    {"WaitBeforeKickOff", nullptr, &RuleParameters::waitBeforeKickOff_s},
    {"AgentRadius", &FieldGeometry::agentRadius_m, nullptr},
    {"BallRadius", &FieldGeometry::ballRadius_m, nullptr},
    {"BallMass", &FieldGeometry::ballMass_kg, nullptr},
    {"RuleGoalPauseTime", nullptr, &RuleParameters::goalPauseTime_s},
    {"RuleKickInPauseTime", nullptr, &RuleParameters::kickInPauseTime_s},
    {"RuleHalfTime", nullptr, &RuleParameters::halfTime_s},
    {"PassModeMinOppBallDist", nullptr, &RuleParameters::passModeMinOppBallDist_m},
    {"PassModeDuration", nullptr, &RuleParameters::passModeDuration_s},
}};

// Reads "((name v ...)...)" from r (positioned before its '(') into state. `message` is the
// index stamped on fouls; errors name `source` and the byte offset.
Status readPredicates(SExprReader& r, std::string_view source, std::uint64_t message,
                      MonitorState& state);

}  // namespace scorpius::protocol
