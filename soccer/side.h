#pragma once
// Sides and player ids: values, never pointers, so they cross folder boundaries freely.

#include <cstdint>
#include <string_view>

namespace scorpius {

enum class Side : std::uint8_t { Unknown, Left, Right };

constexpr std::string_view sideName(Side s) {
  switch (s) {
    case Side::Left:
      return "left";
    case Side::Right:
      return "right";
    case Side::Unknown:
      break;
  }
  return "unknown";
}

constexpr Side opposite(Side s) {
  return s == Side::Left ? Side::Right : (s == Side::Right ? Side::Left : Side::Unknown);
}

struct PlayerId {
  Side side = Side::Unknown;
  std::uint8_t unum = 0;  // 1..11 on the wire; 0 while the server has not assigned one
  friend bool operator==(const PlayerId&, const PlayerId&) = default;
};

}  // namespace scorpius
