#pragma once
// PassTypeEngine: paper section III "DM for pass" over assets/fuzzy/pass_type.fll. Gives the
// pass type (Secure / Normal / Risky) and the Max Allowed Pass Error for a ball position and
// a receiver situation. infer() runs fuzzylite (and can trace); lookup() reads the sampled
// surface, shared read-only between clones.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "agent/fuzzy/fuzzy_engine.h"
#include "agent/fuzzy/lookup_surface.h"
#include "soccer/decision_trace.h"
#include "soccer/result.h"

namespace scorpius::agent {

// The one pass-type vocabulary is soccer's (DecisionTrace carries it too).
using scorpius::PassType;
using scorpius::passTypeName;

struct PassTypeInputs {
  double ballX_m = 0.0;                 // ball x in the team frame (attacking +x)
  double receiverFreeDistance_m = 0.0;  // receiver to his nearest opponent
};

struct PassTypeDecision {
  PassType type = PassType::Secure;
  double passTypeValue = 0.0;          // crisp PassType output: 0 Secure .. 2 Risky
  double maxAllowedPassError_m = 0.0;  // crisp MaxAllowedPassError output
};

class PassTypeEngine {
 public:
  // Variables and terms pass_type.fll must have, in index order.
  static EngineSpec spec();
  // Surface grid: 0.25 m along BallPosition (121 nodes), 0.125 m along ReceiverSituation (49).
  static Result<PassTypeEngine> load(const std::string& fllPath);

  [[nodiscard]] PassTypeEngine clone() const;
  PassTypeDecision infer(const PassTypeInputs& in, FuzzyTrace* trace = nullptr);
  [[nodiscard]] PassTypeDecision lookup(const PassTypeInputs& in) const;

  [[nodiscard]] FuzzyEngine& engine() { return engine_; }
  [[nodiscard]] const LookupSurface& surface() const { return *surface_; }

 private:
  PassTypeEngine(FuzzyEngine engine, std::shared_ptr<const LookupSurface> surface);
  FuzzyEngine engine_;
  std::shared_ptr<const LookupSurface> surface_;
};

// The crisp PassType value rounded to its nearest term (the terms sit on 0, 1, 2).
PassType passTypeFromValue(double value);

}  // namespace scorpius::agent
