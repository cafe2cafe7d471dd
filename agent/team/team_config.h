#pragma once
// TeamConfig: which team plays (the full method or the paper's "previous version"), under
// which name, from which assets, with which parts of the method switched on.

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

#include "agent/play/player_brain.h"
#include "soccer/result.h"
#include "soccer/side.h"

namespace scorpius::agent {

enum class TeamKind : std::uint8_t {
  Scorpius,  // the full method: fuzzy strategy, pass type and positioning, marking, say
  Baseline,  // paper §V's previous version: same skills, crisp rules (all switches off)
};

[[nodiscard]] std::string_view teamKindName(TeamKind k);
// "scorpius" or "baseline"; errors name the text.
[[nodiscard]] Result<TeamKind> parseTeamKind(std::string_view text);

struct TeamConfig {
  std::string name = "Scorpius";
  TeamKind kind = TeamKind::Scorpius;
  // The side we expect the server to give us (first to init is left); Unknown accepts any.
  Side hint = Side::Unknown;
  std::string assetDir = "assets";  // holds params/, formations/, fuzzy/
  std::string formation = "4_4_2";
  PlaySwitches switches;  // ablations; the baseline's are all off
  // The server profile (assets/profiles/*.json) of the server we play on: its kick, drive,
  // catch and pan-tilt replace agent.json's body (bodyForServerProfile). Empty: agent.json's
  // body as it is (it describes the embedded profile).
  std::string serverProfile;
  // How long step() waits for each player's percept: 0 for an in-process server that has
  // already delivered them; a few ms over TCP.
  std::chrono::milliseconds pollTimeout{0};
  // Whether the decision traces carry the predicted ball path (DecisionTrace::ballPath_m,
  // 16 ball predictions per player and cycle, about 8 % of an embedded match's work). Only
  // the overlays and the trace file read it, never a decision, so a match that neither
  // renders nor writes traces leaves it empty and plays the same match.
  bool ballPathsInTraces = true;
};

// The body an agent plays with on a server of this profile (the JSON text of
// assets/profiles/*.json; `source` names it in errors), from agent.json's `base`:
//   kick speeds per power   base x (forcePerPower_N x steps) / 0.232 (the embedded profile's
//                           0.0232 N x 10 steps, for which agent.json's speeds were measured)
//   maxKickForce            kick.maxPower;  maxKickDegree: base, at most kick.maxElevation_deg
//   kickReach / catchReach  effectorRadius_m + ball radius 0.042 + kick / catch margin_m
//   maxSpeed, time constant drive.accelPerPower_mps2 x maxPower / damping_per_s, 1 / damping
//   catch area, pan, tilt   catch.areaDepth_m / areaHalfWidth_m, pantilt.maxDelta*_deg
// (simspark-protocols.md 5.5.2-5.5.6: 0.7.3's 0.7 N gives 4.83 m/s per power on the ground.)
[[nodiscard]] Result<BodyParams> bodyForServerProfile(std::string_view profileJson,
                                                      std::string_view source,
                                                      const BodyParams& base);
// The same from a file; errors name the path.
[[nodiscard]] Result<BodyParams> loadBodyForServerProfile(const std::string& path,
                                                          const BodyParams& base);

// `params` playing on a server with `body` (from bodyForServerProfile). agent.json describes
// the embedded profile, so where the server's catch reach differs from agent.json's, the
// opponent goalie's reach that the shoot and pass DMs assume (players.goalieReach_m) moves by
// the same amount: on the stock server (1.842 m) our shooters know his longer arm, on a
// smaller keeper his shorter one. The embedded profile leaves every number as it was.
[[nodiscard]] AgentParams withServerBody(AgentParams params, const BodyParams& body);

// The two teams as the issue defines them; both play the same formation and skills.
[[nodiscard]] TeamConfig scorpiusTeam(std::string name, std::string assetDir);
[[nodiscard]] TeamConfig baselineTeam(std::string name, std::string assetDir);

}  // namespace scorpius::agent
