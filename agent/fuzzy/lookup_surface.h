#pragma once
// LookupSurface: a fuzzy engine sampled on a regular grid once at load, then evaluated by
// multilinear interpolation. Read-only after sampling, so one surface can be shared by all
// agents (std::shared_ptr<const LookupSurface>); agreement with fuzzylite is tested in
// tests/agent/lookup_surface_test.cpp and the speed-up measured in bench/agent/.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "agent/fuzzy/fuzzy_engine.h"

namespace scorpius::agent {

struct SurfaceAxis {
  double min = 0.0;
  double max = 1.0;
  std::size_t samples = 2;  // grid nodes along this input, both ends included (>= 2)
};

class LookupSurface {
 public:
  static constexpr std::size_t kMaxInputs = 3;

  // Samples `engine` over each input's full range with samplesPerInput[i] nodes (>= 2) per
  // input. Channels: every output's crisp value (spec order), then every output's spec terms'
  // aggregated activations (output-major). Throws std::invalid_argument on a bad grid shape.
  static LookupSurface sample(FuzzyEngine& engine, std::span<const std::size_t> samplesPerInput);

  [[nodiscard]] std::size_t inputCount() const { return axes_.size(); }
  [[nodiscard]] std::size_t outputCount() const { return outputs_; }
  [[nodiscard]] std::size_t channelCount() const { return channels_; }
  [[nodiscard]] std::size_t nodeCount() const { return values_.size() / channels_; }
  [[nodiscard]] const SurfaceAxis& axis(std::size_t input) const { return axes_.at(input); }
  // Channel index of output `output`'s spec term `term` activation.
  [[nodiscard]] std::size_t termChannel(std::size_t output, std::size_t term) const {
    return termOffset_.at(output) + term;
  }

  // All channels at `inputs` (clamped into the grid; a non-finite input gives the engine's
  // defaults and zero activations, as FuzzyEngine::infer does).
  void evaluate(std::span<const double> inputs, std::span<double> channels) const;
  [[nodiscard]] double evaluate(std::span<const double> inputs, std::size_t channel) const;

 private:
  struct Cell {
    std::array<std::size_t, kMaxInputs> index{};  // lower node per input
    std::array<double, kMaxInputs> frac{};        // position inside the cell, [0, 1]
  };
  [[nodiscard]] bool locate(std::span<const double> inputs, Cell& cell) const;
  [[nodiscard]] std::size_t nodeOffset(const Cell& cell, unsigned corner) const;

  std::vector<SurfaceAxis> axes_;
  std::vector<std::size_t> strides_;     // node stride per input (last input fastest)
  std::vector<std::size_t> termOffset_;  // first term channel per output
  std::vector<double> defaults_;         // channel values for non-finite inputs
  std::size_t outputs_ = 0;
  std::size_t channels_ = 1;
  std::vector<double> values_;  // node-major, channel fastest
};

}  // namespace scorpius::agent
