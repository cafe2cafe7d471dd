#pragma once
// One ball trajectory with its ground contacts solved once. The pass and shot makers ask one
// launched ball many questions (where is it after s metres, how high, how fast); the free
// functions of ball_model.h walk every flight again, Newton solve of each contact included,
// on each question. at() and timeToCover() run the same operations in the same order on the
// stored segments, so they give the free functions' doubles bit for bit.
// The contacts are solved lazily, in order, as far as a question needs them: most questions
// are about the ball up to a target a few metres away, and a pass or a shot at a target
// keeps bouncing on long after it (the later flights were half of a trajectory's cost).
// A question past the solved flights solves the next ones exactly as the full walk would, so
// the answers do not depend on the order of the questions. The lazy state makes the const
// queries write to the object: one Trajectory is not for concurrent use by several threads.

#include <array>
#include <optional>

#include "soccer/ball_model.h"

namespace scorpius::ball {

class Trajectory {
 public:
  Trajectory(const BallState& s, const BallModelParams& p);
  // predict(s, dt_s, p), bit for bit.
  [[nodiscard]] BallState at(double dt_s) const;
  // timeToCover(s, distance_m, p), bit for bit.
  [[nodiscard]] std::optional<double> timeToCover(double distance_m) const;
  // timeUntilSpeedBelow(s, speed_mps, p), bit for bit.
  [[nodiscard]] double timeUntilSpeedBelow(double speed_mps) const;

  // The contacts a prediction follows at most (ball_model.cpp stops there too).
  static constexpr int kMaxContacts = 24;

  Trajectory(const Trajectory& other);
  Trajectory& operator=(const Trajectory& other);
  ~Trajectory() = default;

 private:
  // No member initializers: a trajectory is made for every power a search tries, and the
  // slots past flightCount_ are never read, so they are left unset rather than zeroed.
  struct Flight {
    Eigen::Vector3d startPos_m;  // the state the flight starts from
    Eigen::Vector3d startVel_mps;
    double duration_s;
    double horizontalSpeed_mps;  // at the start of the flight
    double covered_m;            // horizontal distance of the whole flight
  };
  // Solves the next flight (true), or, once the ball no longer flies, the rolling remainder
  // (false, and every later call returns false at once).
  bool solveNext() const;
  // |v_xy| of the start state, whatever has been solved so far.
  [[nodiscard]] double startHorizontalSpeed() const;

  BallModelParams p_;
  mutable std::array<Flight, kMaxContacts> flights_;  // the first flightCount_ are solved
  mutable int flightCount_ = 0;
  mutable BallState next_;        // the state the next flight starts from (after its bounce)
  mutable bool rolling_ = false;  // all flights solved; roll_ holds the rolling remainder
  mutable BallState roll_;        // start of the rolling remainder
};

}  // namespace scorpius::ball
