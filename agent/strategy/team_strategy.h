#pragma once
// Strategy: the paper's four team strategies (section IV, Fig. 8a), in the order of their
// crisp values 0..3 in assets/fuzzy/strategy.fll.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

namespace scorpius::agent {

enum class Strategy : std::uint8_t { Danger, Careful, Attack, GoodToGoal };

inline constexpr std::array<std::string_view, 4> kStrategyNames{"Danger", "Careful", "Attack",
                                                                "GoodToGoal"};

constexpr std::string_view strategyName(Strategy s) {
  return kStrategyNames[static_cast<std::size_t>(s)];
}

// The term nearest a crisp strategy value (terms sit on 0, 1, 2, 3).
inline Strategy strategyFromValue(double value) {
  const double r = std::isfinite(value) ? std::clamp(std::round(value), 0.0, 3.0) : 1.0;
  return static_cast<Strategy>(static_cast<int>(r));
}

}  // namespace scorpius::agent
