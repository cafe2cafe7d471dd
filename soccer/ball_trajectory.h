#pragma once
// One ball trajectory with its ground contacts solved once. The pass and shot makers ask one
// launched ball many questions (where is it after s metres, how high, how fast); the free
// functions of ball_model.h walk every flight again, Newton solve of each contact included,
// on each question. at() and timeToCover() run the same operations in the same order on the
// stored segments, so they give the free functions' doubles bit for bit.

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

  // The contacts a prediction follows at most (ball_model.cpp stops there too).
  static constexpr int kMaxContacts = 24;

 private:
  struct Flight {
    BallState start;
    double duration_s = 0.0;
    double horizontalSpeed_mps = 0.0;  // at the start of the flight
    double covered_m = 0.0;            // horizontal distance of the whole flight
  };
  BallModelParams p_;
  std::array<Flight, kMaxContacts> flights_{};
  int flightCount_ = 0;
  BallState roll_;  // start of the rolling remainder
};

}  // namespace scorpius::ball
