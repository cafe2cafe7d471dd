#include "agent/fuzzy/pass_type_engine.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace scorpius::agent {

namespace {
constexpr std::size_t kPassTypeOut = 0;
constexpr std::size_t kMaxErrorOut = 1;
}  // namespace

EngineSpec PassTypeEngine::spec() {
  return EngineSpec{{{"BallPosition", {"Danger", "Safe", "Risk"}},
                     {"ReceiverSituation", {"Bad", "Normal", "Good"}}},
                    {{"PassType", {"Secure", "Normal", "Risky"}},
                     {"MaxAllowedPassError", {"Small", "Medium", "Large"}}}};
}

PassType passTypeFromValue(double value) {
  const double r = std::isfinite(value) ? std::clamp(std::round(value), 0.0, 2.0) : 0.0;
  return static_cast<PassType>(static_cast<int>(r));
}

PassTypeEngine::PassTypeEngine(FuzzyEngine engine, std::shared_ptr<const LookupSurface> surface)
    : engine_(std::move(engine)), surface_(std::move(surface)) {}

Result<PassTypeEngine> PassTypeEngine::load(const std::string& fllPath) {
  Result<FuzzyEngine> engine = FuzzyEngine::loadFile(fllPath, spec());
  if (!engine) return engine.error();
  const std::array<std::size_t, 2> grid{121, 49};
  auto surface = std::make_shared<const LookupSurface>(LookupSurface::sample(*engine, grid));
  return PassTypeEngine(std::move(engine).value(), std::move(surface));
}

PassTypeEngine PassTypeEngine::clone() const {
  return PassTypeEngine(engine_.clone(), surface_);
}

PassTypeDecision PassTypeEngine::infer(const PassTypeInputs& in, FuzzyTrace* trace) {
  const std::array<double, 2> inputs{in.ballX_m, in.receiverFreeDistance_m};
  std::array<double, 2> out{};
  if (trace != nullptr) {
    engine_.infer(inputs, out, *trace);
  } else {
    engine_.infer(inputs, out);
  }
  return {passTypeFromValue(out[kPassTypeOut]), out[kPassTypeOut], out[kMaxErrorOut]};
}

PassTypeDecision PassTypeEngine::lookup(const PassTypeInputs& in) const {
  const std::array<double, 2> inputs{in.ballX_m, in.receiverFreeDistance_m};
  const double type = surface_->evaluate(inputs, kPassTypeOut);
  return {passTypeFromValue(type), type, surface_->evaluate(inputs, kMaxErrorOut)};
}

}  // namespace scorpius::agent
