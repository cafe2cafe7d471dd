#include "agent/fuzzy/positioning_engine.h"

namespace scorpius::agent {

EngineSpec PositioningEngine::spec() {
  const std::vector<std::string> distances{"Close", "Medium", "Far"};
  return EngineSpec{{{"BallPosition", {"Sec1", "Sec2", "Sec3", "Sec4"}}},
                    {{"GoalieDistance", distances},
                     {"DefenderDistance", distances},
                     {"HalfBackDistance", distances},
                     {"AttackerDistance", distances}}};
}

PositioningEngine::PositioningEngine(FuzzyEngine engine,
                                     std::shared_ptr<const LookupSurface> surface)
    : engine_(std::move(engine)), surface_(std::move(surface)) {}

Result<PositioningEngine> PositioningEngine::load(const std::string& fllPath) {
  Result<FuzzyEngine> engine = FuzzyEngine::loadFile(fllPath, spec());
  if (!engine) return engine.error();
  const std::array<std::size_t, 1> grid{601};
  auto surface = std::make_shared<const LookupSurface>(LookupSurface::sample(*engine, grid));
  return PositioningEngine(std::move(engine).value(), std::move(surface));
}

PositioningEngine PositioningEngine::clone() const {
  return PositioningEngine(engine_.clone(), surface_);
}

PositioningDistances PositioningEngine::infer(double ballX_m, FuzzyTrace* trace) {
  const std::array<double, 1> in{ballX_m};
  PositioningDistances d;
  if (trace != nullptr) {
    engine_.infer(in, d.byRole_m, *trace);
  } else {
    engine_.infer(in, d.byRole_m);
  }
  return d;
}

PositioningDistances PositioningEngine::lookup(double ballX_m) const {
  const std::array<double, 1> in{ballX_m};
  PositioningDistances d;
  for (std::size_t r = 0; r < d.byRole_m.size(); ++r) d.byRole_m[r] = surface_->evaluate(in, r);
  return d;
}

double PositioningEngine::lookup(double ballX_m, Role role) const {
  const std::array<double, 1> in{ballX_m};
  return surface_->evaluate(in, static_cast<std::size_t>(role));
}

}  // namespace scorpius::agent
