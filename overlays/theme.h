#pragma once
// Theme: every overlay colour, one table. The legend is built from the same table, so colours
// and legend cannot disagree. The file assets/themes/default.json holds the same values as
// defaultTheme() (a test checks it).
//
// File format (JSON): {"version": 1, "colours": {"<key>": [r, g, b, a], ...}} with channels in
// 0..1; keys that are missing keep their default, unknown keys are errors.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "overlays/layer.h"
#include "render/draw_list.h"
#include "soccer/result.h"

namespace scorpius::overlays {

enum class ThemeColour : std::uint8_t {
  LeftTeam,
  RightTeam,
  PassSecure,
  PassNormal,
  PassRisky,
  PassChosen,
  Refused,
  DribbleOk,
  DribbleBlocked,
  ShootTarget,
  ShootChosen,
  BallPath,
  BallPathActual,
  BallStop,
  Marking,
  Nearest,
  OwnerOurs,
  OwnerTheirs,
  OwnerUnknown,
  Section,
  SectionActive,
  Say,
  Panel,
  Text,
  Count
};
inline constexpr std::size_t kThemeColourCount = static_cast<std::size_t>(ThemeColour::Count);

struct ThemeEntry {
  std::string_view key;    // the JSON key
  std::string_view label;  // the legend text; empty: not a legend entry
  Layer layer;             // the legend shows the entry only when this layer is on
  render::Rgba colour;     // the built-in default
};

// In ThemeColour order.
extern const std::array<ThemeEntry, kThemeColourCount> kThemeEntries;

struct Theme {
  std::array<render::Rgba, kThemeColourCount> colours{};
  [[nodiscard]] render::Rgba operator[](ThemeColour c) const {
    return colours[static_cast<std::size_t>(c)];
  }
  friend bool operator==(const Theme&, const Theme&) = default;
};

Theme defaultTheme();
Result<Theme> parseTheme(std::string_view json, std::string_view inputName);
Result<Theme> loadTheme(const std::filesystem::path& path);

}  // namespace scorpius::overlays
