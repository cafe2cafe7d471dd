#include "overlay_scene.h"

#include <array>
#include <cmath>
#include <numbers>

namespace scorpius::overlays::testing {
namespace {

using V2 = Eigen::Vector2d;

// Left team attacking +x, mid-match; the right team defends around its own half.
constexpr std::array<std::array<double, 2>, 11> kLeft = {{{-13.5, 0.0},
                                                          {-6.5, -5.5},
                                                          {-7.5, -1.8},
                                                          {-7.0, 2.2},
                                                          {-6.0, 6.0},
                                                          {-1.0, -6.0},
                                                          {5.5, -2.5},
                                                          {0.5, 3.0},
                                                          {4.0, 6.5},
                                                          {2.6, 1.0},
                                                          {7.5, 3.8}}};
constexpr std::array<std::array<double, 2>, 11> kRight = {{{13.8, 0.2},
                                                           {10.0, -4.5},
                                                           {10.5, -1.0},
                                                           {10.2, 2.5},
                                                           {9.5, 6.0},
                                                           {6.0, -6.5},
                                                           {4.6, 1.3},
                                                           {6.5, 1.2},
                                                           {5.5, 5.5},
                                                           {1.5, -2.0},
                                                           {-2.0, 1.5}}};

Player sphere(Side side, int unum, double x, double y) {
  Player p;
  p.id = PlayerId{side, static_cast<std::uint8_t>(unum)};
  p.kind = BodyKind::Sphere;
  p.pos_m = Eigen::Vector3d(x, y, p.radius_m);
  p.heading_rad = side == Side::Left ? 0.0 : std::numbers::pi;
  return p;
}

V2 at(const std::array<std::array<double, 2>, 11>& team, int unum) {
  return {team[unum - 1][0], team[unum - 1][1]};
}

PlayerId L(int unum) {
  return {Side::Left, static_cast<std::uint8_t>(unum)};
}
PlayerId R(int unum) {
  return {Side::Right, static_cast<std::uint8_t>(unum)};
}

PassCandidateTrace pass(int receiver, PassType type, bool ok, Refusal refusal, double err,
                        double risk, double t1, double t2) {
  PassCandidateTrace c;
  c.receiver = L(receiver);
  c.type = type;
  c.target_m = at(kLeft, receiver);
  c.ok = ok;
  c.refusal = refusal;
  c.maxPassError_rad = err;
  c.risk = risk;
  c.t1_s = t1;
  c.t2_s = t2;
  return c;
}

void addHolderDecision(DecisionTrace& t) {
  t.action = "Pass";
  t.reason = "secure pass to 7, risk 0.08";
  t.isNearestToBall = true;
  t.say = "pass 7";
  t.pass.evaluated = true;
  t.pass.chosen = 0;
  t.pass.candidates = {
      pass(7, PassType::Secure, true, Refusal::Accepted, 0.10, 0.08, 0.42, 1.35),
      pass(11, PassType::Normal, true, Refusal::Accepted, 0.16, 0.31, 0.42, 0.95),
      pass(9, PassType::Risky, false, Refusal::Intercepted, 0.22, 0.74, 0.42, 0.60),
      pass(8, PassType::Normal, false, Refusal::OpponentFirstToBall, 0.16, 0.55, 0.42, 0.38)};
  t.dribble = {
      true,         false, Refusal::OpponentInCone, V2(2.9, 1.0), 0.0, 0.6, 2.5, {R(7)}, 0.8,
      V2(3.8, 1.0), L(10)};
  t.shoot.evaluated = true;
  t.shoot.chosen = 3;
  const std::array<double, 5> dts = {-0.32, -0.05, 0.18, 0.41, 0.12};
  for (int i = 0; i < 5; ++i) {
    ShootTargetTrace g;
    g.shot.target_m = V2(15.0, -0.8 + 0.4 * i);
    g.dt_s = dts[static_cast<std::size_t>(i)];
    g.ok = g.dt_s > 0.1;
    g.refusal = g.ok ? Refusal::Accepted : Refusal::GoalieFaster;
    g.goalie = R(1);
    t.shoot.targets.push_back(g);
  }
  // The chosen pass: 5.1 m/s decelerating along 10 -> 7 until the ball stops after 1.6 s.
  const V2 from(2.9, 1.0), dir = (at(kLeft, 7) - from).normalized();
  for (int k = 0; k <= 8; ++k) {
    const double s = 0.2 * k;
    t.ballPath_m.push_back(from + dir * (5.1 * s - 1.55 * s * s));
  }
  t.checks = {{"CanShootToGoal", false, "best dt 0.41 < keep-ball margin"},
              {"CanPass", true, "secure to 7, risk 0.08"},
              {"CanDribble", false, "OpponentInCone (right 7)"}};
  t.skills = {{"Pass", "Kick", 2}, {"Kick", "GoBehindBall", 9}};
}

DecisionTrace teamTrace(Side side, int unum, const std::array<double, 4>& membership, int chosen,
                        int ownership) {
  const auto& team = side == Side::Left ? kLeft : kRight;
  DecisionTrace t;
  t.player = {side, static_cast<std::uint8_t>(unum)};
  t.cycle = 15623;
  t.time_s = 312.46;
  t.action = "Position";
  t.selfPos_m = at(team, unum);
  t.ball.pos_m = Eigen::Vector3d(2.9, 1.0, 0.042);
  t.ballConfidence = 0.95;
  t.ballOwnership = ownership;
  t.strategy.evaluated = true;
  t.strategy.membership = membership;
  t.strategy.chosen = chosen;
  t.strategy.crispOutput = chosen;
  t.strategy.firedRules = {"if BallPosition is Sec3 then Strategy is Attack"};
  // Home positions: the formation slot shifted 2 m towards the ball's side of the field.
  const double sign = side == Side::Left ? 1.0 : -1.0;
  const V2 home = at(team, unum) + V2(sign * -0.8, 0.0);
  t.strategy.homePosition_m = home;
  const V2 half = unum == 1 ? V2(1.2, 2.0) : V2(2.6, 2.2);
  t.strategy.areaMin_m = home - half;
  t.strategy.areaMax_m = home + half;
  return t;
}

}  // namespace

Frame overlayFrame() {
  Frame frame;
  frame.index = 1562;
  frame.game.time_s = 312.46;
  frame.game.scoreLeft = 1;
  frame.game.playMode = PlayMode::PlayOn;
  frame.game.teamLeft = "Scorpius";
  frame.game.teamRight = "Baseline";
  frame.ball.pos_m = Eigen::Vector3d(2.9, 1.0, 0.042);  // just in front of left #10
  for (int i = 1; i <= 11; ++i)
    frame.players.push_back(sphere(Side::Left, i, kLeft[i - 1][0], kLeft[i - 1][1]));
  for (int i = 1; i <= 11; ++i)
    frame.players.push_back(sphere(Side::Right, i, kRight[i - 1][0], kRight[i - 1][1]));
  return frame;
}

std::vector<DecisionTrace> overlayTraces() {
  std::vector<DecisionTrace> traces;
  for (int unum = 1; unum <= 11; ++unum) {
    traces.push_back(teamTrace(Side::Left, unum, {0.0, 0.35, 0.65, 0.0}, 2, 1));
  }
  addHolderDecision(traces[9]);
  DecisionTrace& marker = traces[3];  // left #4 marks the right forward #11
  marker.action = "Mark";
  marker.mark = {true,       true,          Refusal::Accepted,
                 V2(-9, -1), V2(-4, 4),     MarkMode::Player,
                 R(11),      V2(-2.7, 1.2), {{R(11), V2(-2.0, 1.5), false, 0.9, 0.8}}};
  for (int unum = 1; unum <= 11; ++unum) {
    traces.push_back(teamTrace(Side::Right, unum, {0.2, 0.8, 0.0, 0.0}, 1, 0));
  }
  DecisionTrace& nearest = traces[11 + 6];  // right #7 is their nearest to the ball
  nearest.isNearestToBall = true;
  nearest.action = "GoToBall";
  return traces;
}

std::vector<Eigen::Vector3d> overlayActualPath() {
  // The real ball ran a little left of the prediction (noise in the kick direction).
  std::vector<Eigen::Vector3d> path;
  const Eigen::Vector2d from(2.9, 1.0), to(5.2, -2.1);
  for (int k = 0; k <= 10; ++k) {
    const double f = 1.0 - std::pow(1.0 - k / 10.0, 2.0);
    const Eigen::Vector2d p =
        from + f * (to - from) + Eigen::Vector2d(0.0, 0.25 * std::sin(f * 3.1));
    path.emplace_back(p.x(), p.y(), 0.042);
  }
  return path;
}

}  // namespace scorpius::overlays::testing
