#include "agent/fuzzy/lookup_surface.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace scorpius::agent {

LookupSurface LookupSurface::sample(FuzzyEngine& engine,
                                    std::span<const std::size_t> samplesPerInput) {
  const std::size_t n = engine.inputCount();
  if (n == 0 || n > kMaxInputs || samplesPerInput.size() != n) {
    throw std::invalid_argument(engine.source() + ": a lookup surface needs 1.." +
                                std::to_string(kMaxInputs) + " inputs and one sample count each");
  }
  LookupSurface s;
  s.outputs_ = engine.outputCount();
  s.channels_ = s.outputs_;
  for (std::size_t o = 0; o < s.outputs_; ++o) {
    s.termOffset_.push_back(s.channels_);
    s.channels_ += engine.spec().outputs[o].terms.size();
  }
  s.defaults_.assign(s.channels_, 0.0);
  for (std::size_t o = 0; o < s.outputs_; ++o) s.defaults_[o] = engine.outputDefault(o);

  std::size_t nodes = 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (samplesPerInput[i] < 2) throw std::invalid_argument(engine.source() + ": < 2 samples");
    const ValueRange r = engine.inputRange(i);
    s.axes_.push_back({r.min, r.max, samplesPerInput[i]});
    nodes *= samplesPerInput[i];
  }
  s.strides_.assign(n, 1);
  for (std::size_t i = n - 1; i > 0; --i) s.strides_[i - 1] = s.strides_[i] * s.axes_[i].samples;

  s.values_.resize(nodes * s.channels_);
  std::vector<double> in(n);
  std::vector<double> out(s.outputs_);
  for (std::size_t node = 0; node < nodes; ++node) {
    for (std::size_t i = 0; i < n; ++i) {
      const SurfaceAxis& a = s.axes_[i];
      const std::size_t k = (node / s.strides_[i]) % a.samples;
      // Exact end points: the last node is max itself, not min + (samples-1)*step.
      in[i] = k + 1 == a.samples ? a.max
                                 : a.min + (a.max - a.min) * static_cast<double>(k) /
                                               static_cast<double>(a.samples - 1);
    }
    engine.infer(in, out);
    double* v = &s.values_[node * s.channels_];
    for (std::size_t o = 0; o < s.outputs_; ++o) {
      v[o] = out[o];
      const std::size_t terms = engine.spec().outputs[o].terms.size();
      for (std::size_t t = 0; t < terms; ++t) {
        v[s.termOffset_[o] + t] = engine.outputTermActivation(o, t);
      }
    }
  }
  return s;
}

bool LookupSurface::locate(std::span<const double> inputs, Cell& cell) const {
  if (inputs.size() != axes_.size()) {
    throw std::invalid_argument("lookup surface evaluated with " + std::to_string(inputs.size()) +
                                " inputs, expected " + std::to_string(axes_.size()));
  }
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    if (!std::isfinite(inputs[i])) return false;
    const SurfaceAxis& a = axes_[i];
    const double cells = static_cast<double>(a.samples - 1);
    const double u = std::clamp((inputs[i] - a.min) / (a.max - a.min), 0.0, 1.0) * cells;
    const double lower = std::min(std::floor(u), cells - 1.0);
    cell.index[i] = static_cast<std::size_t>(lower);
    cell.frac[i] = u - lower;
  }
  return true;
}

std::size_t LookupSurface::nodeOffset(const Cell& cell, unsigned corner) const {
  std::size_t node = 0;
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    node += (cell.index[i] + ((corner >> i) & 1U)) * strides_[i];
  }
  return node * channels_;
}

void LookupSurface::evaluate(std::span<const double> inputs, std::span<double> channels) const {
  if (channels.size() != channels_) {
    throw std::invalid_argument("lookup surface: wrong channel count");
  }
  Cell cell;
  if (!locate(inputs, cell)) {
    std::copy(defaults_.begin(), defaults_.end(), channels.begin());
    return;
  }
  std::fill(channels.begin(), channels.end(), 0.0);
  const unsigned corners = 1U << axes_.size();
  for (unsigned corner = 0; corner < corners; ++corner) {
    double w = 1.0;
    for (std::size_t i = 0; i < axes_.size(); ++i) {
      w *= ((corner >> i) & 1U) ? cell.frac[i] : 1.0 - cell.frac[i];
    }
    if (w == 0.0) continue;
    const double* v = &values_[nodeOffset(cell, corner)];
    for (std::size_t c = 0; c < channels_; ++c) channels[c] += w * v[c];
  }
}

double LookupSurface::evaluate(std::span<const double> inputs, std::size_t channel) const {
  Cell cell;
  if (!locate(inputs, cell)) return defaults_.at(channel);
  double sum = 0.0;
  const unsigned corners = 1U << axes_.size();
  for (unsigned corner = 0; corner < corners; ++corner) {
    double w = 1.0;
    for (std::size_t i = 0; i < axes_.size(); ++i) {
      w *= ((corner >> i) & 1U) ? cell.frac[i] : 1.0 - cell.frac[i];
    }
    if (w != 0.0) sum += w * values_[nodeOffset(cell, corner) + channel];
  }
  return sum;
}

}  // namespace scorpius::agent
