#pragma once
// MonitorDecoder: turns the monitor stream of rcssserver3d 0.7.x (TCP 3200 payloads or
// sparkmonitor.log lines) into Frames. Each message is
//   (<predicates>)(RSG|RDS 0 1)(<nodes>)
// (simspark-protocols.md section 3). Game state and the scene graph are kept across messages,
// because deltas carry only what changed.
//
//   MonitorDecoder d;
//   for (auto& payload : payloads) {
//     if (Status s = d.decode(payload); !s) { log(s.error().message); continue; }  // next RSG
//     resyncs if (d.hasScene()) render(d.frame());
//   }

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "protocol/monitor_predicates.h"
#include "protocol/scene_frame.h"
#include "protocol/scene_graph.h"
#include "soccer/frame.h"
#include "soccer/result.h"

namespace scorpius::protocol {

enum class MonitorMessageKind : std::uint8_t { None, Full, Delta };

struct MonitorStats {
  std::uint64_t messages = 0;    // decode() calls
  std::uint64_t fullScenes = 0;  // RSG decoded
  std::uint64_t deltas = 0;      // RDS decoded
  std::uint64_t failed = 0;      // messages that returned an error
};

// What one monitor message may hold; more is an error for that message (docs/reliability.md).
inline constexpr std::size_t kDefaultMaxRobots = 64;  // a full match has 22
struct MonitorLimits {
  std::size_t maxDepth = kDefaultMaxDepth;            // nesting of the S-expression
  std::size_t maxSceneNodes = kDefaultMaxSceneNodes;  // nodes of a full scene
  std::size_t maxRobots = kDefaultMaxRobots;          // Naos and spheres in a full scene
};

class MonitorDecoder {
 public:
  MonitorDecoder() = default;
  explicit MonitorDecoder(const MonitorLimits& limits) : limits_(limits) {
    scene_.setMaxNodes(limits.maxSceneNodes);
  }

  // Decodes one payload (without its length prefix). Errors are one line:
  // "monitor message <index>: byte <offset>: <what>". After an error in the scene part the
  // scene is dropped and deltas fail until the next full scene; the game state kept so far
  // (from valid predicates) stays.
  Status decode(std::string_view payload);

  // The scene as of the last message: ball, players with body parts, game state, field.
  // Frame.index is the index of the last decoded message (0-based, counting every decode()).
  [[nodiscard]] Frame frame() const;
  // The same into an existing Frame, reusing its storage (no allocation in a steady stream).
  void frameInto(Frame& out) const;

  [[nodiscard]] const GameState& game() const { return state_.game; }
  [[nodiscard]] const FieldGeometry& field() const { return state_.field; }
  [[nodiscard]] const MonitorState& state() const { return state_; }
  [[nodiscard]] bool hasScene() const { return scene_.valid(); }
  [[nodiscard]] const SceneGraph& scene() const { return scene_; }
  [[nodiscard]] MonitorMessageKind lastKind() const { return lastKind_; }
  [[nodiscard]] const MonitorLimits& limits() const { return limits_; }
  [[nodiscard]] const MonitorStats& stats() const { return stats_; }
  // Predicates and scene items we skipped because we do not know them.
  [[nodiscard]] std::uint64_t unknownItems() const {
    return state_.unknownPredicates + scene_.unknownItems();
  }
  // Sets the index the next message gets (e.g. a log reader resuming at record n).
  void setNextMessageIndex(std::uint64_t index) { nextIndex_ = index; }
  void reset();

 private:
  Status decodeHeader(SExprReader& r, MonitorMessageKind& kind);
  Status checkRobots(std::size_t offset);

  MonitorLimits limits_;
  MonitorState state_;
  mutable SceneGraph scene_;      // mutable: world poses are a cache filled on demand
  mutable SceneObjects objects_;  // ball/robot classification, cached per full scene
  MonitorMessageKind lastKind_ = MonitorMessageKind::None;
  MonitorStats stats_;
  std::uint64_t nextIndex_ = 0;
  std::uint64_t lastIndex_ = 0;
  std::string source_;  // "monitor message <n>", rebuilt in place per message
};

}  // namespace scorpius::protocol
