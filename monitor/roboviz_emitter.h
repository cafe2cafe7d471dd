#pragma once
// RoboVizEmitter: our agents' decision overlays in the RoboViz drawing protocol
// (roboviz-drawing-protocol.md), so stock RoboViz (and our own monitor on UDP 32769) shows why
// each agent acts. Per trace: overlays/ builds the player's DrawList, its world-space commands
// become RoboViz shapes in sets "<L|R>.<NN>.<layer>." (zero-padded and dot-terminated: section
// 6's prefix gotcha), the action becomes the agent annotation, and one swap("<L|R>.<NN>.")
// shows the new frame at once. Every datagram stays within 512 bytes (section 1).

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "monitor/roboviz_receiver.h"
#include "monitor/tcp_connection.h"
#include "monitor/trace_sender.h"
#include "overlays/layer.h"
#include "overlays/theme.h"
#include "protocol/roboviz_wire.h"
#include "render/draw_list.h"
#include "soccer/decision_trace.h"

namespace scorpius::cli {

// "L.07." for left #7: the set prefix of one player; its swap refreshes only that player.
std::string roboVizPlayerPrefix(PlayerId player);

// The world-space commands of `list` as RoboViz shapes in sets prefix + layer name + ".".
// Screen-space commands (panels, legend) have no RoboViz equivalent and are left out.
// Polylines become line chains, cones and filled discs convex polygons, texts annotations.
std::vector<protocol::RoboVizCommand> roboVizShapesOf(const render::DrawList& list,
                                                      const std::string& prefix);

// The layers RoboViz can show: every world-space decision layer, without our own RoboViz
// layer (that would echo received drawings back) and the screen-only focus and legend.
overlays::LayerSet roboVizLayers();

// One player's whole RoboViz frame: its shapes, its agent annotation (the action) and the swap.
std::vector<protocol::RoboVizCommand> roboVizFrameOf(const DecisionTrace& trace,
                                                     overlays::LayerSet layers,
                                                     const overlays::Theme& theme);

struct RoboVizEmitterCounters {
  UdpSendCounters udp;
  std::uint64_t frames = 0;  // player frames sent (one swap each)
  std::uint64_t shapes = 0;
  std::uint64_t unencodable = 0;  // frames dropped because a command did not encode
};

class RoboVizEmitter {
 public:
  static Result<RoboVizEmitter> open(const Endpoint& to,
                                     overlays::LayerSet layers = roboVizLayers(),
                                     overlays::Theme theme = overlays::defaultTheme());
  // Sends one frame per trace that has a player (unum and side known).
  void emit(std::span<const DecisionTrace> traces);
  [[nodiscard]] const RoboVizEmitterCounters& counters() const { return counters_; }
  [[nodiscard]] const std::string& firstError() const { return firstError_; }
  [[nodiscard]] const Endpoint& target() const { return to_; }

 private:
  RoboVizEmitter(UdpSocket socket, Endpoint to, overlays::LayerSet layers, overlays::Theme theme)
      : socket_(std::move(socket)), to_(std::move(to)), layers_(layers), theme_(std::move(theme)) {}
  void note(const std::string& error);

  UdpSocket socket_;
  Endpoint to_;
  overlays::LayerSet layers_;
  overlays::Theme theme_;
  RoboVizEmitterCounters counters_;
  std::string firstError_;
};

}  // namespace scorpius::cli
