#pragma once
// RoboVizEmitter: our agents' decision overlays in the RoboViz drawing protocol
// (roboviz-drawing-protocol.md), so stock RoboViz (and our own monitor on UDP 32769) shows why
// each agent acts. Per trace: overlays/ builds the player's DrawList, its world-space commands
// become RoboViz shapes in sets "<L|R>.<NN>.<layer>." (zero-padded and dot-terminated: section
// 6's prefix gotcha), the action becomes the agent annotation, and one swap("<L|R>.<NN>.")
// shows the new frame at once. Every datagram stays within 512 bytes (section 1). A sender-side
// rate limit (RoboVizSendLimit) drops whole frames, never parts of one, and counts them.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "monitor/roboviz_receiver.h"
#include "monitor/send_budget.h"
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

// Why a limit: RoboViz reads its drawing port in one thread into a 512-byte buffer and keeps
// the socket's default kernel receive buffer (Linux net.core.rmem_default, 208 KiB, which holds
// 166 datagrams of any size up to 512 bytes, measured). What does not fit is dropped by the
// kernel, uncounted, swaps included. Measured on the traces of a seeded match: a player's frame
// is about 8.4 datagrams, so 22 players at real time (one cycle per 0.02 s) send about 185 per
// cycle, 9,200 a second; an embedded match runs some 200 times faster than real time. The
// default rate is the one our own receiver takes (`monitor --roboviz-rate`), which passes a
// real-time match whole, and the burst is one cycle's worth of it; the burst is above the 166 a
// default buffer holds, so RoboViz must read while a cycle arrives, as with any 22 drawing
// agents at real time.
inline constexpr double kDefaultRoboVizSendRate = kDefaultMaxDatagramsPerSecond;
inline constexpr double kRoboVizSendBurst = kDefaultRoboVizSendRate * 0.02;

struct RoboVizSendLimit {
  double datagramsPerSecond = kDefaultRoboVizSendRate;  // 0: no limit
  double burstDatagrams = kRoboVizSendBurst;
};

struct RoboVizEmitterCounters {
  UdpSendCounters udp;
  std::uint64_t frames = 0;  // player frames sent (one swap each)
  std::uint64_t shapes = 0;
  std::uint64_t unencodable = 0;        // frames dropped because a command did not encode
  std::uint64_t overRateFrames = 0;     // frames not sent: over the rate limit
  std::uint64_t overRateDatagrams = 0;  // their datagrams
};

class RoboVizEmitter {
 public:
  static Result<RoboVizEmitter> open(const Endpoint& to, RoboVizSendLimit limit = {},
                                     overlays::LayerSet layers = roboVizLayers(),
                                     overlays::Theme theme = overlays::defaultTheme());
  // Sends one frame per trace that has a player (unum and side known), each whole or not at
  // all within the rate limit; now_s is seconds on a monotonic clock (default: steady_clock).
  void emit(std::span<const DecisionTrace> traces);
  void emit(std::span<const DecisionTrace> traces, double now_s);
  [[nodiscard]] const RoboVizEmitterCounters& counters() const { return counters_; }
  [[nodiscard]] const std::string& firstError() const { return firstError_; }
  [[nodiscard]] const Endpoint& target() const { return to_; }
  [[nodiscard]] double datagramsPerSecond() const { return budget_.perSecond(); }

 private:
  RoboVizEmitter(UdpSocket socket, Endpoint to, RoboVizSendLimit limit, overlays::LayerSet layers,
                 overlays::Theme theme)
      : socket_(std::move(socket)),
        to_(std::move(to)),
        budget_(limit.datagramsPerSecond, limit.burstDatagrams),
        layers_(layers),
        theme_(theme) {}
  void note(const std::string& error);

  UdpSocket socket_;
  Endpoint to_;
  SendBudget budget_;
  overlays::LayerSet layers_;
  overlays::Theme theme_;
  RoboVizEmitterCounters counters_;
  std::string firstError_;
};

// "  roboviz to H:P: N player frames, S shapes in D datagrams (F dropped); O frames (Q
// datagrams) over the rate limit of R/s (--roboviz-rate)" and the first error, one line each.
std::string roboVizSummary(const RoboVizEmitter& emitter);

}  // namespace scorpius::cli
