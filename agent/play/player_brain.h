#pragma once
// PlayerBrain: one player's phase 2 for one cycle. From the world model it works out who is
// nearest to the ball and who owns it (§IV.A/B), the team strategy (fuzzy, or fixed Careful
// when switched off), the strategic area and position, runs phase 1 with the fuzzy pass type,
// selects the action (Fig. 10 lists, the goalie's list, the set plays) and runs the skill
// that carries it out. Everything it decided goes into the cycle's DecisionTrace.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "agent/decide/phase1.h"
#include "agent/play/action_selection.h"
#include "agent/play/attack_play.h"
#include "agent/play/play_assets.h"
#include "agent/skills/action.h"
#include "agent/skills/kick_to_skill.h"
#include "agent/strategy/ball_ownership.h"
#include "agent/strategy/role.h"
#include "agent/world/world_model.h"
#include "soccer/decision_trace.h"

namespace scorpius::agent {

// The method's parts that a team may switch off (TeamConfig; the baseline has all off).
struct PlaySwitches {
  bool strategy = true;  // fuzzy strategy and positioning; off: static home positions
  bool passType = true;  // fuzzy pass type per receiver; off: always Normal
  bool dribble = true;
  bool marking = true;
  bool say = true;
};

class PlayerBrain {
 public:
  PlayerBrain(const PlayAssets& assets, PlaySwitches switches);

  // One cycle: fills `a` (own-side frame) and `trace` (field frame, overwritten).
  void decide(const WorldModel& wm, Action& a, DecisionTrace& trace);
  // Off: the traces' ballPath_m stays empty (TeamConfig::ballPathsInTraces); on by default.
  void setBallPathsInTraces(bool on) { ballPaths_ = on; }

 private:
  struct Situation {  // what phase 2 worked out before selecting (own-side frame)
    bool nearest = false;
    int ownership = -1;
    Eigen::Vector2d controllable_m = Eigen::Vector2d::Zero();
    double strategyValue = 1.0;
    FieldRect area;
    Eigen::Vector2d home_m = Eigen::Vector2d::Zero();
    Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
    std::optional<Eigen::Vector2d> runSpot;  // attack_play.h finishing spot, own frame
  };

  [[nodiscard]] Situation assess(const WorldModel& wm, DecisionTrace& trace);
  [[nodiscard]] Phase1Inputs phase1Inputs(const WorldModel& wm, const Situation& s) const;
  void playField(const WorldModel& wm, const Situation& s, bool mayPlayBall, Action& a,
                 DecisionTrace& trace);
  void playGoalie(const WorldModel& wm, const Situation& s, bool mayPlayBall, Action& a,
                  DecisionTrace& trace);
  void kickWith(const WorldModel& wm, PlayAction action, const Phase1Result& r, Action& a,
                DecisionTrace& trace);
  void goTo(const WorldModel& wm, const Eigen::Vector2d& target, std::string_view skill, Action& a,
            DecisionTrace& trace) const;

  const PlayAssets& assets_;
  PlaySwitches switches_;
  bool ballPaths_ = true;
  // writePhase1Trace's horizon for the trace's ball path: none (negative) when it is off.
  [[nodiscard]] double ballPathHorizon_s() const { return ballPaths_ ? kBallPathHorizon_s : -1.0; }
  KickToSkill kick_{"KickTo"};
  bool kicking_ = false;  // last cycle ran kick_ (so its state machine carries on)
  // The kick being carried out: its action, order, ball position when chosen, cycles since.
  PlayAction committed_ = PlayAction::Clear;
  KickToOrder order_;
  PassTrace committedPass_;  // field frame, as written in the cycle the pass was chosen
  Eigen::Vector2d committedBall_m = Eigen::Vector2d::Zero();
  int committedCycles_ = 0;
  double indirectKick_s_ = -1e9;  // server time of our last kick in an indirect restart
  double indirectMode_s_ = -1e9;  // server time we last saw an indirect restart mode
  [[nodiscard]] bool carryingOn(const WorldModel& wm) const;
  // assess()'s list of every player believed in, kept so a cycle does not allocate it.
  std::vector<PlayerSnapshot> players_;
};

}  // namespace scorpius::agent
