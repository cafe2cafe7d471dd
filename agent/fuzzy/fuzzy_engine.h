#pragma once
// FuzzyEngine: one fuzzylite engine loaded from an .fll rule base (assets/fuzzy/), validated
// once, cloned per agent (process() mutates the engine, so engines are never shared), and
// addressed by index in the order an EngineSpec names the variables.

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "agent/fuzzy/fuzzy_trace.h"
#include "soccer/result.h"

namespace scorpius::agent {

// A variable the caller relies on: its name and the terms it must have, in the order the
// caller indexes them.
struct VariableSpec {
  std::string name;
  std::vector<std::string> terms;
};

// What a rule base must provide. Inputs and outputs are indexed in this order by infer().
struct EngineSpec {
  std::vector<VariableSpec> inputs;
  std::vector<VariableSpec> outputs;
};

struct ValueRange {
  double min = 0.0;
  double max = 0.0;
};

class FuzzyEngine {
 public:
  // Loads and validates `path`. Errors are one line: "<path>[:line]: <what is wrong>".
  static Result<FuzzyEngine> loadFile(const std::string& path, const EngineSpec& spec);
  // The same from text; `sourceName` names it in errors.
  static Result<FuzzyEngine> loadText(std::string_view fll, const std::string& sourceName,
                                      const EngineSpec& spec);

  FuzzyEngine(FuzzyEngine&&) noexcept;
  FuzzyEngine& operator=(FuzzyEngine&&) noexcept;
  FuzzyEngine(const FuzzyEngine&) = delete;
  FuzzyEngine& operator=(const FuzzyEngine&) = delete;
  ~FuzzyEngine();

  // An independent engine with the same rule base (fl::Engine::clone), one per agent.
  [[nodiscard]] FuzzyEngine clone() const;

  [[nodiscard]] const std::string& source() const;  // file name (or sourceName) it came from
  [[nodiscard]] const std::string& name() const;    // "Engine:" name in the .fll
  [[nodiscard]] const EngineSpec& spec() const;
  [[nodiscard]] std::size_t inputCount() const;
  [[nodiscard]] std::size_t outputCount() const;
  [[nodiscard]] std::size_t ruleCount() const;
  [[nodiscard]] ValueRange inputRange(std::size_t input) const;
  [[nodiscard]] ValueRange outputRange(std::size_t output) const;
  [[nodiscard]] double outputDefault(std::size_t output) const;

  // One inference. `inputs` in spec order (clamped into each range; any non-finite input
  // gives every output its default). `outputs` receives the crisp values in spec order.
  void infer(std::span<const double> inputs, std::span<double> outputs);
  // The same, also filling `trace` (allocates: meant for the decision trace, not hot loops).
  void infer(std::span<const double> inputs, std::span<double> outputs, FuzzyTrace& trace);
  // Membership of `x` in the spec term `term` of input / output variable `var` (the shapes
  // as written in the .fll; for plots and overlays).
  [[nodiscard]] double inputTermMembership(std::size_t var, std::size_t term, double x) const;
  [[nodiscard]] double outputTermMembership(std::size_t var, std::size_t term, double x) const;
  // After infer(): the aggregated activation of output `output`'s spec term `term`.
  [[nodiscard]] double outputTermActivation(std::size_t output, std::size_t term) const;

  struct Impl;  // opaque: keeps fuzzylite types out of this header

 private:
  explicit FuzzyEngine(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace scorpius::agent
