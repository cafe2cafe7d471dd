#pragma once
// MonitorEncoder: the inverse of MonitorDecoder for our embedded simulation. From the state of
// a sphere-agent match it writes monitor payloads in rcssserver3d 0.7.3's exact format
// (simspark-protocols.md sections 3.1-3.6): a full state (RSG) with the environment
// predicates, play_modes and the whole node tree; deltas (RDS) with `time`, the game state
// that changed, SLTs that moved by more than 0.005 since last sent, and `(setVisible v)` for
// every mesh on the first delta after a full state.
//
//   MonitorEncoder enc({.fullStateInterval_s = 3.0});   // 3.0 = sparkmonitor.log cadence
//   logWriter.write(enc.encode(scene));

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "protocol/monitor_predicates.h"
#include "protocol/monitor_scene_spec.h"
#include "protocol/sexpr_writer.h"
#include "soccer/frame.h"

namespace scorpius::protocol {

struct SphereAgentView {
  PlayerId id;  // side Unknown and unum 0 until the agent has sent init
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // body centre, world frame
  double radius_m = 0.22;
};

struct MonitorScene {
  double simTime_s = 0.0;  // server time (not game time): drives the periodic full states
  FieldGeometry field;
  RuleParameters rules;
  GameState game;
  std::optional<FoulEvent> foul;  // a foul called since the last message
  Eigen::Isometry3d ball{Eigen::Translation3d(0.0, 0.0, 0.042)};
  std::vector<SphereAgentView> spheres;  // in connection order
};

// The spheres and ball of a Frame (Nao players are skipped), heading as rotation about z.
MonitorScene sceneFromFrame(const Frame& frame, double simTime_s);

struct MonitorEncoderOptions {
  double fullStateInterval_s = 0.0;  // > 0: also a full state when this much sim time passed
  double sltThreshold = 0.005;       // sparkmonitor.cpp: SLT resent when an element moves more
};

class MonitorEncoder {
 public:
  explicit MonitorEncoder(MonitorEncoderOptions options = {});

  // The next payload (no length prefix), valid until the next call. A full state is written
  // for the first message, when agents join, leave or get their side and number, when the
  // field changes, after requestFullState(), and periodically if the options say so.
  std::string_view encode(const MonitorScene& scene);
  void requestFullState() { fullRequested_ = true; }  // as after (reqfullstate)

  [[nodiscard]] bool lastWasFull() const { return lastWasFull_; }
  [[nodiscard]] std::uint64_t messagesWritten() const { return messages_; }

 private:
  bool needsFullState(const MonitorScene& scene) const;
  void rebuild(const MonitorScene& scene);
  void updatePoses(const MonitorScene& scene);
  void writePredicates(const MonitorScene& scene, bool full);
  void writeFullNode(std::uint32_t i);
  void writeDeltaNode(std::uint32_t i);

  MonitorEncoderOptions options_;
  SExprWriter w_;
  SceneSpec spec_;
  std::vector<std::array<double, 16>> sent_;  // SLT last sent per node
  std::vector<PlayerId> agents_;              // identities the current tree was built for
  std::vector<double> radii_;
  FieldGeometry sentField_;  // environment of the last full state
  RuleParameters sentRules_;
  GameState sentGame_;  // game state as of the last message
  double lastFullTime_s = 0.0;
  bool firstDeltaAfterFull_ = false;
  bool fullRequested_ = true;
  bool lastWasFull_ = false;
  std::uint64_t messages_ = 0;
};

}  // namespace scorpius::protocol
