#pragma once
// KickToSkill: the core of the paper's shoot (and of pass, dribble and clear). A player kicks
// only in front of himself (the kick goes along the agent->ball bearing), so he first gets
// behind the ball (Fig. 4): a CABSL-style state machine
//   GoAround  (on the wrong side: circle the ball without pushing it)
//   GoBehind  (onto the kick line behind the ball and in along it, without stopping)
//   Kick      (in reach and the bearing within the order's tolerance: kick)
//   WaitKick  (the kick takes a few cycles to act)
//   Done
// Each state is one function that writes commands and returns the next state.

#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "agent/decide/agent_params.h"
#include "agent/skills/action.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

struct KickToOrder {
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();  // own-side frame
  double power = 0.0;
  double elevation_rad = 0.0;
  // How far the kick bearing may be off the line to the target and still do its job (a shot
  // still inside the posts, a pass inside its allowed error); never below
  // ShootParams::alignTolerance_rad. Wider tolerances kick sooner.
  double tolerance_rad = 0.0;
};

class KickToSkill {
 public:
  enum class State { GoAround, GoBehind, Kick, WaitKick, Done };

  explicit KickToSkill(std::string_view name = "KickTo") : name_(name) {}

  // One cycle. Appends {name, state, stateCycles} to `path`.
  void run(const WorldModel& wm, const KickToOrder& order, const AgentParams& p, Action& a,
           std::vector<SkillTrace>& path);
  void reset() { state_ = State::GoBehind, stateCycles_ = 0; }
  [[nodiscard]] State state() const { return state_; }
  [[nodiscard]] int stateCycles() const { return stateCycles_; }

 private:
  State goAround(const WorldModel& wm, const KickToOrder& o, const AgentParams& p, Action& a);
  State goBehind(const WorldModel& wm, const KickToOrder& o, const AgentParams& p, Action& a);
  State doKick(const WorldModel& wm, const KickToOrder& o, const AgentParams& p, Action& a);
  State waitKick(const AgentParams& p, Action& a);

  std::string_view name_;
  State state_ = State::GoBehind;
  int stateCycles_ = 0;
};

[[nodiscard]] std::string_view stateName(KickToSkill::State s);

// Geometry shared with the decision makers' Tr: how far we stand off the kick line (radians
// between ball->us and the backwards kick direction) and whether the ball is in kick reach.
[[nodiscard]] double offKickLine(const WorldModel& wm, const Eigen::Vector2d& target_m);
[[nodiscard]] bool inKickReach(const WorldModel& wm, const AgentParams& p, double margin_m);
// The order's bearing tolerance (at least ShootParams::alignTolerance_rad), and whether a kick
// commanded now would act: the ball in reach and the bearing inside that tolerance.
[[nodiscard]] double kickTolerance(const KickToOrder& o, const AgentParams& p);
[[nodiscard]] bool kickReady(const WorldModel& wm, const KickToOrder& o, const AgentParams& p);

}  // namespace scorpius::agent
