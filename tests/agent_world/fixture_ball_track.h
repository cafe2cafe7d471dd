#pragma once
// The ball's path in the real rcssserver3d 0.7.3 fixtures (shared/fixtures), decoded with the
// project's own monitor decoder: the paper's "real ball position information given from the
// monitor" (its footnote 4) for the ball-model tests and the Fig. 1 reproduction.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "soccer/frame.h"
#include "soccer/result.h"

namespace scorpius {

struct BallSample {
  std::uint64_t index = 0;  // message index (monitor sample) or 0-based record (log)
  double time_s = 0.0;      // game time
  Eigen::Vector3d pos_m = Eigen::Vector3d::Zero();
};

// Every message's ball position. A name ending in .log is read as a sparkmonitor.log, anything
// else as a monitor capture; the file is looked up in SCORPIUS_FIXTURE_DIR.
Result<std::vector<BallSample>> readFixtureBallTrack(const std::string& fixtureName);

// The samples with first <= index <= last whose position was re-sent (the monitor repeats a
// position until it moves by 5 mm, simspark-protocols.md section 3.4).
std::vector<BallSample> samplesBetween(const std::vector<BallSample>& track, std::uint64_t first,
                                       std::uint64_t last);

// Least-squares k of ln|v_h| = a - k t over the intervals after the first `skip`.
double fitRollingDecay(const std::vector<BallSample>& samples, std::size_t skip);

// Position of sample i with the velocity of the central difference around it.
BallState stateAt(const std::vector<BallSample>& samples, std::size_t i);

}  // namespace scorpius
