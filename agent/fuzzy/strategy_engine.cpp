#include "agent/fuzzy/strategy_engine.h"

namespace scorpius::agent {

EngineSpec StrategyEngine::spec() {
  return EngineSpec{{{"BallPosition", {"Sec1", "Sec2", "Sec3", "Sec4"}}},
                    {{"Strategy", {"Danger", "Careful", "Attack", "GoodToGoal"}}}};
}

StrategyEngine::StrategyEngine(FuzzyEngine engine, std::shared_ptr<const LookupSurface> surface,
                               const StrategyParams& params)
    : engine_(std::move(engine)), surface_(std::move(surface)), params_(params) {}

Result<StrategyEngine> StrategyEngine::load(const std::string& fllPath,
                                            const StrategyParams& params) {
  Result<FuzzyEngine> engine = FuzzyEngine::loadFile(fllPath, spec());
  if (!engine) return engine.error();
  const std::array<std::size_t, 1> grid{601};
  auto surface = std::make_shared<const LookupSurface>(LookupSurface::sample(*engine, grid));
  return StrategyEngine(std::move(engine).value(), std::move(surface), params);
}

StrategyEngine StrategyEngine::clone() const {
  return StrategyEngine(engine_.clone(), surface_, params_);
}

double StrategyEngine::shiftedBallX(double ballX_m, BallOwnership owner) const {
  switch (owner) {
    case BallOwnership::Ours:
      return ballX_m + params_.ourBallShift_m;
    case BallOwnership::Theirs:
      return ballX_m + params_.theirBallShift_m;
    case BallOwnership::Unknown:
      break;
  }
  return ballX_m + params_.unknownBallShift_m;
}

StrategyDecision StrategyEngine::infer(double ballX_m, BallOwnership owner, FuzzyTrace* trace) {
  StrategyDecision d;
  d.shiftedBallX_m = shiftedBallX(ballX_m, owner);
  const std::array<double, 1> in{d.shiftedBallX_m};
  std::array<double, 1> out{};
  if (trace != nullptr) {
    engine_.infer(in, out, *trace);
  } else {
    engine_.infer(in, out);
  }
  d.value = out[0];
  d.strategy = strategyFromValue(d.value);
  for (std::size_t t = 0; t < d.memberships.size(); ++t) {
    d.memberships[t] = engine_.outputTermActivation(0, t);
  }
  return d;
}

StrategyDecision StrategyEngine::lookup(double ballX_m, BallOwnership owner) const {
  StrategyDecision d;
  d.shiftedBallX_m = shiftedBallX(ballX_m, owner);
  const std::array<double, 1> in{d.shiftedBallX_m};
  std::array<double, 5> channels{};
  surface_->evaluate(in, channels);
  d.value = channels[0];
  d.strategy = strategyFromValue(d.value);
  for (std::size_t t = 0; t < d.memberships.size(); ++t) {
    d.memberships[t] = channels[surface_->termChannel(0, t)];
  }
  return d;
}

}  // namespace scorpius::agent
