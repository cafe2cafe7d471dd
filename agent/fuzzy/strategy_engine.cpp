#include "agent/fuzzy/strategy_engine.h"

#include <algorithm>
#include <utility>

#include "protocol/fixed_number.h"

namespace scorpius::agent {

EngineSpec StrategyEngine::spec() {
  return EngineSpec{{{"BallPosition", {"Sec1", "Sec2", "Sec3", "Sec4"}}},
                    {{"Strategy", {"Danger", "Careful", "Attack", "GoodToGoal"}}}};
}

StrategyEngine::StrategyEngine(FuzzyEngine engine, std::shared_ptr<const LookupSurface> surface,
                               const StrategyParams& params, std::vector<RuleConclusion> rules)
    : engine_(std::move(engine)),
      surface_(std::move(surface)),
      params_(params),
      rules_(std::move(rules)) {}

Result<std::vector<StrategyEngine::RuleConclusion>> StrategyEngine::ruleConclusions(
    FuzzyEngine& engine) {
  FuzzyTrace trace;
  const std::array<double, 1> in{0.0};
  std::array<double, 1> out{};
  engine.infer(in, out, trace);  // only for the rule texts
  std::vector<RuleConclusion> rules;
  std::array<int, 4> concluding{};
  for (const FuzzyRuleTrace& r : trace.rules) {
    const auto then = r.text.rfind(" is ");
    const std::string term = then == std::string::npos ? "" : r.text.substr(then + 4);
    const auto it = std::find(kStrategyNames.begin(), kStrategyNames.end(), term);
    if (it == kStrategyNames.end()) {
      return Error{"strategy rule '" + r.text + "': expected 'then Strategy is <term>'"};
    }
    const auto k = static_cast<std::size_t>(it - kStrategyNames.begin());
    if (++concluding[k] > 1) {
      return Error{"strategy rule '" + r.text + "': a second rule concluding " + term +
                   " (firedRules needs one rule per term)"};
    }
    rules.push_back({r.text, k});
  }
  return rules;
}

std::vector<std::string> StrategyEngine::firedRules(const StrategyDecision& d) const {
  std::vector<std::string> fired;
  firedRules(d, fired);
  return fired;
}

void StrategyEngine::firedRules(const StrategyDecision& d, std::vector<std::string>& out) const {
  std::size_t n = 0;
  for (const RuleConclusion& r : rules_) {
    const double degree = d.memberships[r.term];
    if (!(degree > 0.0)) continue;
    // " @%.2f" of the degree: writeFixed writes printf's text, without printf's cost.
    char buf[2 + protocol::kFixedMax] = {' ', '@'};
    const char* end = protocol::writeFixed(buf + 2, degree);
    if (n == out.size()) out.emplace_back();
    out[n].assign(r.text).append(
        buf, static_cast<std::size_t>(end - buf));  // an existing string keeps its storage
    ++n;
  }
  out.resize(n);
}

Result<StrategyEngine> StrategyEngine::load(const std::string& fllPath,
                                            const StrategyParams& params) {
  Result<FuzzyEngine> engine = FuzzyEngine::loadFile(fllPath, spec());
  if (!engine) return engine.error();
  const std::array<std::size_t, 1> grid{601};
  auto surface = std::make_shared<const LookupSurface>(LookupSurface::sample(*engine, grid));
  auto rules = ruleConclusions(*engine);
  if (!rules) return Error{fllPath + ": " + rules.error().message};
  return StrategyEngine(std::move(engine).value(), std::move(surface), params,
                        std::move(rules).value());
}

StrategyEngine StrategyEngine::clone() const {
  return StrategyEngine(engine_.clone(), surface_, params_, rules_);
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
