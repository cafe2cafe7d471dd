#pragma once
// PositioningEngine: paper Fig. 9 over assets/fuzzy/positioning.fll: the distance each role
// keeps to the ball, from the ball position. agent/strategy/positioning.h turns it into a
// strategic position.

#include <array>
#include <memory>
#include <string>

#include "agent/fuzzy/fuzzy_engine.h"
#include "agent/fuzzy/lookup_surface.h"
#include "agent/strategy/role.h"
#include "soccer/result.h"

namespace scorpius::agent {

struct PositioningDistances {
  std::array<double, 4> byRole_m{};  // indexed by Role: Goalie, Defender, HalfBack, Attacker
  [[nodiscard]] double forRole(Role r) const { return byRole_m[static_cast<std::size_t>(r)]; }
};

class PositioningEngine {
 public:
  // Outputs in Role order: GoalieDistance, DefenderDistance, HalfBackDistance, AttackerDistance.
  static EngineSpec spec();
  // Surface grid: 0.05 m along BallPosition (601 nodes).
  static Result<PositioningEngine> load(const std::string& fllPath);

  [[nodiscard]] PositioningEngine clone() const;
  PositioningDistances infer(double ballX_m, FuzzyTrace* trace = nullptr);
  [[nodiscard]] PositioningDistances lookup(double ballX_m) const;
  // lookup(ballX_m).forRole(role) alone (one channel of the surface, not four).
  [[nodiscard]] double lookup(double ballX_m, Role role) const;

  [[nodiscard]] FuzzyEngine& engine() { return engine_; }
  [[nodiscard]] const LookupSurface& surface() const { return *surface_; }

 private:
  PositioningEngine(FuzzyEngine engine, std::shared_ptr<const LookupSurface> surface);
  FuzzyEngine engine_;
  std::shared_ptr<const LookupSurface> surface_;
};

}  // namespace scorpius::agent
