#pragma once
// RoboVizSets: RoboViz's drawing state (Drawings.java + BufferedSet.java, section 6 of
// roboviz-drawing-protocol.md). Shapes go to their set's back buffer; a swap with prefix P
// moves the back buffer to the front for every set whose name starts with P. Agent
// annotations live outside every set, keyed by (team, unum), until cleared.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "protocol/roboviz_wire.h"

namespace scorpius::protocol {

struct RvBufferedSet {
  std::vector<RvShape> front;  // visible
  std::vector<RvShape> back;   // being drawn, invisible until swapped
};

// The visible state at one instant (a copy, so a frame renders what was visible then).
struct RvVisible {
  std::vector<RvShape> shapes;  // front buffers of every set, sets in name order
  std::vector<RvAgentAnnotation> agentAnnotations;  // left team first, by unum
  std::optional<PlayerId> selected;
};

// Shapes held in all sets, front and back buffers together. RoboViz keeps every shape a sender
// never swaps away; the cap keeps such a sender from growing the monitor without bound.
inline constexpr std::size_t kDefaultMaxRvShapes = 65536;

class RoboVizSets {
 public:
  RoboVizSets() = default;
  explicit RoboVizSets(std::size_t maxShapes) : maxShapes_(maxShapes) {}
  void apply(const RoboVizCommand& command);
  void apply(const std::vector<RoboVizCommand>& commands) {
    for (const auto& c : commands) apply(c);
  }
  [[nodiscard]] RvVisible visible() const;
  [[nodiscard]] const std::map<std::string, RvBufferedSet>& sets() const { return sets_; }
  [[nodiscard]] std::size_t swapsApplied() const { return swaps_; }
  // Shapes refused because the sets held maxShapes already.
  [[nodiscard]] std::uint64_t droppedShapes() const { return droppedShapes_; }
  [[nodiscard]] std::size_t shapeCount() const { return shapes_; }

 private:
  void swap(const std::string& prefix);
  static int agentKey(PlayerId id) { return (id.side == Side::Right ? 256 : 0) + id.unum; }

  std::map<std::string, RvBufferedSet> sets_;  // std::map: name order is the drawing order
  std::map<int, RvAgentAnnotation> agentAnnotations_;
  std::optional<PlayerId> selected_;
  std::size_t swaps_ = 0;
  std::size_t maxShapes_ = kDefaultMaxRvShapes;
  std::size_t shapes_ = 0;  // in all front and back buffers
  std::uint64_t droppedShapes_ = 0;
};

}  // namespace scorpius::protocol
