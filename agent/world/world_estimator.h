#pragma once
// WorldEstimator: keeps one agent's WorldModel up to date from its percepts. Self-localisation
// prefers landmarks and falls back to (mypos); the ball and every player run alpha-beta
// filters (the ball's prediction step is the ball model); beliefs age, lose confidence and are
// forgotten; heard teammate messages fill in what is out of view. Deterministic: no clock but
// the percepts' own times.

#include <string>
#include <vector>

#include "agent/decide/agent_params.h"
#include "agent/world/world_model.h"
#include "protocol/agent_perceptors.h"

namespace scorpius::agent {

class WorldEstimator {
 public:
  WorldEstimator(const AgentParams& params, std::string teamName, int unum);

  // One perceptor message (one cycle).
  void update(const protocol::Percept& percept);

  // Tell the estimator what the camera was told to do after the last percept; the server
  // shows it two percepts later (simspark-protocols.md §5.5.6). Radians, relative.
  void notePanTilt(double dPan_rad, double dTilt_rad);

  [[nodiscard]] const WorldModel& model() const { return wm_; }

 private:
  struct PendingPan {
    Cycle applyAt;
    double dPan_rad, dTilt_rad;
  };

  void updateGameState(const protocol::GameStatePercept& gs);
  void applyPendingPan();
  void predictAll(double dt_s);
  void updateSelf(const protocol::Vision& v);
  void updateBall(const protocol::Vision& v, double dt_s);
  void updatePlayers(const protocol::Vision& v);
  void applyHeard(const protocol::HeardMessage& h);
  void ageBeliefs();
  [[nodiscard]] Eigen::Vector3d cameraWorld() const;
  [[nodiscard]] Eigen::Vector3d toOwn3(const Eigen::Vector3d& world) const;
  [[nodiscard]] bool inViewCone(const Eigen::Vector2d& own) const;

  AgentParams params_;
  WorldModel wm_;
  std::vector<PendingPan> pending_;
  double lastUpdate_s_ = -1.0;
  double lastBallUpdate_s_ = -1.0;
  Eigen::Vector3d lastBallMeasured_ = Eigen::Vector3d::Zero();
};

}  // namespace scorpius::agent
