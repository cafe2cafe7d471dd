#pragma once
// Overlay layers: each can be switched on alone. The value is the DrawCmd layer, so the
// renderer's ascending layer order is the stacking order (areas at the bottom, legend on top).

#include <array>
#include <bitset>
#include <cstdint>
#include <string_view>

#include "soccer/result.h"
#include "soccer/side.h"

namespace scorpius::overlays {

enum class Layer : std::uint16_t {
  Areas = 10,      // strategic areas and home positions, role labels
  Strategy = 20,   // fuzzy memberships per team (screen) and the ball's section (field)
  Marking = 30,    // marking assignments
  Dribble = 40,    // dribble cone and the opponents inside it
  Shoot = 50,      // quantised goal targets with dt
  Passes = 60,     // pass candidates of the ball holder
  BallPath = 70,   // predicted ball path with 0.2 s ticks, stop point, actual path
  Ownership = 80,  // nearest-to-ball ring and the ownership indicator
  Say = 90,        // say messages above the speakers
  RoboViz = 100,   // drawings received over the RoboViz protocol
  Focus = 110,     // the focused player's full decision state (screen panel)
  Legend = 120,    // colour legend built from the Theme table
};

inline constexpr std::size_t kLayerCount = 12;
// Command-line names, in the order above.
inline constexpr std::array<std::string_view, kLayerCount> kLayerNames = {
    "areas",    "strategy",  "marking", "dribble", "shoot", "passes",
    "ballpath", "ownership", "say",     "roboviz", "focus", "legend"};
inline constexpr std::array<Layer, kLayerCount> kAllLayers = {
    Layer::Areas,    Layer::Strategy,  Layer::Marking, Layer::Dribble, Layer::Shoot, Layer::Passes,
    Layer::BallPath, Layer::Ownership, Layer::Say,     Layer::RoboViz, Layer::Focus, Layer::Legend};

constexpr std::size_t layerIndex(Layer layer) {
  for (std::size_t i = 0; i < kAllLayers.size(); ++i) {
    if (kAllLayers[i] == layer) return i;
  }
  return 0;
}
constexpr std::string_view layerName(Layer layer) {
  return kLayerNames[layerIndex(layer)];
}

class LayerSet {
 public:
  static LayerSet all() { return LayerSet(std::bitset<kLayerCount>().set()); }
  static LayerSet none() { return LayerSet({}); }
  static LayerSet only(Layer layer) { return none().with(layer); }
  [[nodiscard]] LayerSet with(Layer layer) const {
    LayerSet s = *this;
    s.bits_.set(layerIndex(layer));
    return s;
  }
  [[nodiscard]] LayerSet without(Layer layer) const {
    LayerSet s = *this;
    s.bits_.reset(layerIndex(layer));
    return s;
  }
  [[nodiscard]] bool has(Layer layer) const { return bits_.test(layerIndex(layer)); }
  friend bool operator==(const LayerSet&, const LayerSet&) = default;

 private:
  explicit LayerSet(std::bitset<kLayerCount> bits) : bits_(bits) {}
  std::bitset<kLayerCount> bits_;
};

// "strategy,areas,passes" or "all" or "none"; an unknown name is an error listing valid ones.
Result<LayerSet> parseLayers(std::string_view list);

// --focus: "7" (either team), "L7" / "R7" (one team). Side Unknown means either team.
struct FocusSpec {
  int unum = 0;
  Side side = Side::Unknown;
};
Result<FocusSpec> parseFocus(std::string_view text);

}  // namespace scorpius::overlays
