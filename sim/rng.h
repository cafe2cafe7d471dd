#pragma once
// Rng: xoshiro256** seeded through splitmix64. The draws are written out here (no
// std::*_distribution, whose results differ between standard libraries), so one seed gives the
// same match on every platform. It is part of SimState, never global.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace scorpius::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1) {
    std::uint64_t x = seed;
    for (auto& s : s_) s = splitmix(x);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1), 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Normal N(mean, sigma) by Box-Muller, both values of a pair used in turn; sigma 0 returns
  // mean without drawing, so a profile with noise off does not shift the stream of other draws.
  double gaussian(double mean, double sigma) {
    if (sigma == 0.0) return mean;
    if (hasSpare_) {
      hasSpare_ = false;
      return mean + sigma * spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * kPi * u2);
    hasSpare_ = true;
    return mean + sigma * r * std::cos(2.0 * kPi * u2);
  }

  friend bool operator==(const Rng&, const Rng&) = default;
  // The whole generator state as numbers (no padding bytes), for state hashes.
  [[nodiscard]] std::array<std::uint64_t, 6> words() const {
    std::uint64_t spare = 0;
    std::memcpy(&spare, &spare_, sizeof spare);
    return {s_[0], s_[1], s_[2], s_[3], spare, hasSpare_ ? 1u : 0u};
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::uint64_t s_[4]{};
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

}  // namespace scorpius::sim
