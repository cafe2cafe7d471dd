#pragma once
// StrategyEngine: paper section IV team strategy over assets/fuzzy/strategy.fll. Ball
// ownership (section IV.B) shifts the ball position before inference: the opponent's ball
// is treated as closer to our goal, ours as closer to theirs (docs/fuzzy.md, "Ownership").

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "agent/fuzzy/fuzzy_engine.h"
#include "agent/fuzzy/lookup_surface.h"
#include "agent/strategy/ball_ownership.h"
#include "agent/strategy/team_strategy.h"
#include "soccer/result.h"

namespace scorpius::agent {

struct StrategyParams {
  // Shift of BallPosition (m, team frame) per ownership; designed in docs/fuzzy.md.
  double ourBallShift_m = 2.0;      // ownership 1: lean towards attack
  double theirBallShift_m = -3.0;   // ownership 0: lean towards defence (losing it costs more)
  double unknownBallShift_m = 0.0;  // ownership -1: the ball position alone
};

struct StrategyDecision {
  Strategy strategy = Strategy::Careful;  // the term nearest the crisp value
  double value = 1.0;                     // crisp Strategy output: 0 Danger .. 3 GoodToGoal
  std::array<double, 4> memberships{};    // activation of Danger, Careful, Attack, GoodToGoal
  double shiftedBallX_m = 0.0;            // the BallPosition the engine saw
};

class StrategyEngine {
 public:
  static EngineSpec spec();
  // Surface grid: 0.05 m along BallPosition (601 nodes).
  static Result<StrategyEngine> load(const std::string& fllPath, const StrategyParams& params = {});

  [[nodiscard]] StrategyEngine clone() const;
  StrategyDecision infer(double ballX_m, BallOwnership owner, FuzzyTrace* trace = nullptr);
  [[nodiscard]] StrategyDecision lookup(double ballX_m, BallOwnership owner) const;
  [[nodiscard]] double shiftedBallX(double ballX_m, BallOwnership owner) const;
  // The rules of strategy.fll that fired for a decision, as "<rule text> @<degree>", from the
  // decision's memberships: each of the paper's four rules is the only one concluding its
  // strategy term, so that term's activation is the rule's firing degree (checked at load).
  // Costs no inference, so lookup() callers can trace rules every cycle.
  [[nodiscard]] std::vector<std::string> firedRules(const StrategyDecision& d) const;
  // The same list written over `out` (its strings reused), for a caller that traces every cycle.
  void firedRules(const StrategyDecision& d, std::vector<std::string>& out) const;

  [[nodiscard]] FuzzyEngine& engine() { return engine_; }
  [[nodiscard]] const LookupSurface& surface() const { return *surface_; }
  [[nodiscard]] const StrategyParams& params() const { return params_; }

 private:
  struct RuleConclusion {
    std::string text;
    std::size_t term = 0;  // the Strategy term the rule concludes
  };
  StrategyEngine(FuzzyEngine engine, std::shared_ptr<const LookupSurface> surface,
                 const StrategyParams& params, std::vector<RuleConclusion> rules);
  static Result<std::vector<RuleConclusion>> ruleConclusions(FuzzyEngine& engine);
  FuzzyEngine engine_;
  std::shared_ptr<const LookupSurface> surface_;
  StrategyParams params_;
  std::vector<RuleConclusion> rules_;
};

}  // namespace scorpius::agent
