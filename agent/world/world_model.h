#pragma once
// WorldModel: the paper's "data bank in which the information about the environment is stored"
// (footnote 3). Plain data, kept up to date by WorldEstimator from percepts and read by skills
// and decision makers. Everything here is in the OWN-SIDE frame: origin at the centre spot, +x
// towards the goal we attack, whatever side we play on (the frame of beam, drive and mypos).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "soccer/decision_trace.h"
#include "soccer/field_geometry.h"
#include "soccer/frame.h"
#include "soccer/play_mode.h"
#include "soccer/side.h"

namespace scorpius::agent {

enum class BeliefSource : std::uint8_t { None, Seen, Heard, Predicted };

struct SelfBelief {
  Eigen::Vector2d pos_m = Eigen::Vector2d::Zero();
  double z_m = 0.22;  // camera (sphere centre) height
  Eigen::Vector2d vel_mps = Eigen::Vector2d::Zero();
  double panWorld_rad = 0.0;  // camera pan in WORLD axes (the static vision frame), wrapped
  double tilt_rad = 0.0;
  double pendingPan_rad = 0.0;  // commanded but not yet in the percepts (2 cycles, §5.5.6)
  double pendingTilt_rad = 0.0;
  double lastFix_s = -1.0;  // server time of the last position fix
  bool fixFromLandmarks = false;
  int landmarksUsed = 0;
};

struct BallBelief {
  BallState state;           // own-side frame
  double lastSeen_s = -1.0;  // server time of the last measurement (seen or heard)
  double confidence = 0.0;   // 0 unknown .. 1 seen this cycle
  BeliefSource source = BeliefSource::None;
  // Ball minus camera as last seen, advanced by both velocities since: exact to the vision
  // noise (0.1 % of the distance) where the absolute position also carries our own
  // localisation error, so kicks aim with it.
  Eigen::Vector3d relative_m = Eigen::Vector3d::Zero();
  double relativeSeen_s = -1.0;
  [[nodiscard]] bool known() const { return source != BeliefSource::None; }
};

struct PlayerBelief {
  PlayerId id;
  Eigen::Vector2d pos_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d vel_mps = Eigen::Vector2d::Zero();
  double lastSeen_s = -1.0;
  double confidence = 0.0;
  BeliefSource source = BeliefSource::None;
  [[nodiscard]] bool isGoalie() const { return id.unum == 1; }
};

struct WorldModel {
  PlayerId self;  // side and unum once the server has assigned them
  std::string teamName;
  Cycle cycle = 0;            // percepts received
  double serverTime_s = 0.0;  // (time (now ...))
  double gameTime_s = 0.0;    // GS t
  PlayMode playMode = PlayMode::BeforeKickOff;
  int scoreOwn = 0, scoreTheirs = 0;
  FieldGeometry field;

  SelfBelief me;
  BallBelief ball;
  std::vector<PlayerBelief> teammates;  // without ourselves
  std::vector<PlayerBelief> opponents;
  std::array<int, 12> markedBy{};  // heard: teammate unum -> opponent unum it marks (0: none)

  [[nodiscard]] Eigen::Vector2d ownGoal() const { return {-field.halfLength(), 0.0}; }
  [[nodiscard]] Eigen::Vector2d theirGoal() const { return {field.halfLength(), 0.0}; }
  [[nodiscard]] Eigen::Vector2d ballPos() const { return ball.state.pos_m.head<2>(); }
  // Ball minus our camera: from the relative track when seen within maxAge_s, else absolute.
  [[nodiscard]] Eigen::Vector3d ballFromMe(double maxAge_s = 0.25) const;
  [[nodiscard]] const PlayerBelief* opponentGoalie() const;
  [[nodiscard]] const PlayerBelief* teammate(int unum) const;
  [[nodiscard]] const PlayerBelief* opponent(int unum) const;
};

// Own-side frame <-> field (world) frame: the right team's frame is the field turned by pi.
[[nodiscard]] Eigen::Vector2d toField(Side side, const Eigen::Vector2d& own);
[[nodiscard]] Eigen::Vector2d fromField(Side side, const Eigen::Vector2d& field);
[[nodiscard]] double angleToField(Side side, double own_rad);
[[nodiscard]] double wrapAngle(double a_rad);  // into (-pi, pi]

}  // namespace scorpius::agent
