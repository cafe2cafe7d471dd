#pragma once
// Role: the paper's four player roles (section IV), assigned statically by uniform number
// through the formation file. One name table serves the JSON reader and the traces.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace scorpius::agent {

enum class Role : std::uint8_t { Goalie, Defender, HalfBack, Attacker };

inline constexpr std::array<std::string_view, 4> kRoleNames{"goalie", "defender", "halfback",
                                                            "attacker"};

constexpr std::string_view roleName(Role r) {
  return kRoleNames[static_cast<std::size_t>(r)];
}

constexpr std::optional<Role> parseRole(std::string_view name) {
  for (std::size_t i = 0; i < kRoleNames.size(); ++i) {
    if (kRoleNames[i] == name) return static_cast<Role>(i);
  }
  return std::nullopt;
}

}  // namespace scorpius::agent
