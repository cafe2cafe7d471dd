#include "agent/fuzzy/fuzzy_engine.h"

#include <fl/Headers.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace scorpius::agent {

struct FuzzyEngine::Impl {
  std::unique_ptr<fl::Engine> engine;
  std::string source;
  std::string name;
  EngineSpec spec;
  std::vector<fl::InputVariable*> inputs;                 // spec order
  std::vector<fl::OutputVariable*> outputs;               // spec order
  std::vector<std::vector<const fl::Term*>> inputTerms;   // spec order per input
  std::vector<std::vector<const fl::Term*>> outputTerms;  // spec order per output
  std::vector<fl::Rule*> rules;                           // file order, all blocks
};

namespace {

// fuzzylite messages end in "\n{at <function> [line:<n>]}" (its own source position): keep
// the first line only, which quotes the offending text.
std::string firstLine(const std::string& text) {
  const auto end = text.find('\n');
  return text.substr(0, end);
}

// 1-based line of the first line of `fll` that contains `needle`, or 0.
std::size_t lineOf(std::string_view fll, const std::string& needle) {
  if (needle.empty()) return 0;
  std::size_t line = 1;
  std::size_t begin = 0;
  while (begin <= fll.size()) {
    const std::size_t end = std::min(fll.find('\n', begin), fll.size());
    if (fll.substr(begin, end - begin).find(needle) != std::string_view::npos) return line;
    begin = end + 1;
    ++line;
  }
  return 0;
}

// The text a fuzzylite message quotes: after "here: ", else the first "<...>".
std::string quotedText(const std::string& message) {
  if (const auto at = message.find("here: "); at != std::string::npos) {
    return message.substr(at + 6);
  }
  const auto open = message.find('<');
  const auto close = message.find('>', open);
  if (open != std::string::npos && close != std::string::npos) {
    return message.substr(open + 1, close - open - 1);
  }
  return {};
}

Error errorAt(const std::string& source, std::string_view fll, const std::string& needle,
              const std::string& what) {
  const std::size_t line = lineOf(fll, needle);
  std::string where = source;
  if (line > 0) where += ":" + std::to_string(line);
  return Error{where + ": " + what};
}

std::string joinStatus(const std::string& status) {
  std::string out;
  std::istringstream lines(status);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    if (!out.empty()) out += "; ";
    out += line;
  }
  return out;
}

// Resolves the spec's variables and terms to fuzzylite pointers; the message says which
// name is missing.
Status bindSpec(FuzzyEngine::Impl& impl, std::string_view fll) {
  fl::Engine& e = *impl.engine;
  const EngineSpec& spec = impl.spec;
  impl.inputs.clear();
  impl.outputs.clear();
  impl.outputTerms.clear();
  impl.inputTerms.clear();
  for (const VariableSpec& v : spec.inputs) {
    if (!e.hasInputVariable(v.name)) {
      return errorAt(impl.source, fll, "", "missing input variable '" + v.name + "'");
    }
    fl::InputVariable* var = e.getInputVariable(v.name);
    std::vector<const fl::Term*> terms;
    for (const std::string& t : v.terms) {
      if (!var->hasTerm(t)) {
        return errorAt(impl.source, fll, "InputVariable: " + v.name,
                       "input '" + v.name + "' has no term '" + t + "'");
      }
      terms.push_back(var->getTerm(t));
    }
    impl.inputs.push_back(var);
    impl.inputTerms.push_back(std::move(terms));
  }
  for (const VariableSpec& v : spec.outputs) {
    if (!e.hasOutputVariable(v.name)) {
      return errorAt(impl.source, fll, "", "missing output variable '" + v.name + "'");
    }
    fl::OutputVariable* var = e.getOutputVariable(v.name);
    std::vector<const fl::Term*> terms;
    for (const std::string& t : v.terms) {
      if (!var->hasTerm(t)) {
        return errorAt(impl.source, fll, "OutputVariable: " + v.name,
                       "output '" + v.name + "' has no term '" + t + "'");
      }
      terms.push_back(var->getTerm(t));
    }
    impl.outputs.push_back(var);
    impl.outputTerms.push_back(std::move(terms));
  }
  if (e.numberOfInputVariables() != spec.inputs.size() ||
      e.numberOfOutputVariables() != spec.outputs.size()) {
    return errorAt(impl.source, fll, "",
                   "expected " + std::to_string(spec.inputs.size()) + " inputs and " +
                       std::to_string(spec.outputs.size()) + " outputs, found " +
                       std::to_string(e.numberOfInputVariables()) + " and " +
                       std::to_string(e.numberOfOutputVariables()));
  }
  impl.rules.clear();
  for (fl::RuleBlock* block : e.ruleBlocks()) {
    for (fl::Rule* rule : block->rules()) impl.rules.push_back(rule);
  }
  return Ok{};
}

// Rules that did not load keep their text; parse again to get fuzzylite's reason.
Status checkRules(const FuzzyEngine::Impl& impl, std::string_view fll) {
  for (const fl::Rule* rule : impl.rules) {
    if (rule->isLoaded()) continue;
    std::string reason = "rule does not load";
    try {
      std::unique_ptr<fl::Rule> parsed(fl::Rule::parse(rule->getText(), impl.engine.get()));
    } catch (const std::exception& ex) {
      reason = firstLine(ex.what());
    }
    return errorAt(impl.source, fll, rule->getText(), "rule '" + rule->getText() + "': " + reason);
  }
  if (impl.rules.empty()) return errorAt(impl.source, fll, "", "no rules");
  return Ok{};
}

Status checkDefaults(const FuzzyEngine::Impl& impl, std::string_view fll) {
  for (const fl::OutputVariable* out : impl.engine->outputVariables()) {
    if (!std::isfinite(out->getDefaultValue())) {
      return errorAt(impl.source, fll, "OutputVariable: " + out->getName(),
                     "output '" + out->getName() + "' has default " +
                         fl::Op::str(out->getDefaultValue()) +
                         "; every output needs a numeric default (used when no rule fires)");
    }
  }
  return Ok{};
}

}  // namespace

FuzzyEngine::FuzzyEngine(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FuzzyEngine::FuzzyEngine(FuzzyEngine&&) noexcept = default;
FuzzyEngine& FuzzyEngine::operator=(FuzzyEngine&&) noexcept = default;
FuzzyEngine::~FuzzyEngine() = default;

Result<FuzzyEngine> FuzzyEngine::loadFile(const std::string& path, const EngineSpec& spec) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open file"};
  std::ostringstream text;
  text << in.rdbuf();
  return loadText(text.str(), path, spec);
}

Result<FuzzyEngine> FuzzyEngine::loadText(std::string_view fll, const std::string& sourceName,
                                          const EngineSpec& spec) {
  auto impl = std::make_unique<Impl>();
  impl->source = sourceName;
  impl->spec = spec;
  try {
    impl->engine.reset(fl::FllImporter().fromString(std::string(fll)));
  } catch (const std::exception& ex) {
    const std::string what = firstLine(ex.what());
    return errorAt(sourceName, fll, quotedText(what), what);
  }
  impl->name = impl->engine->getName();
  if (Status s = bindSpec(*impl, fll); !s) return s.error();
  if (Status s = checkRules(*impl, fll); !s) return s.error();
  if (Status s = checkDefaults(*impl, fll); !s) return s.error();
  std::string status;
  if (!impl->engine->isReady(&status)) {
    return errorAt(sourceName, fll, "", "engine not ready: " + joinStatus(status));
  }
  return FuzzyEngine(std::move(impl));
}

FuzzyEngine FuzzyEngine::clone() const {
  auto impl = std::make_unique<Impl>();
  impl->engine.reset(impl_->engine->clone());
  impl->source = impl_->source;
  impl->name = impl_->name;
  impl->spec = impl_->spec;
  // Cannot fail: the clone has the variables the original was validated with.
  (void)bindSpec(*impl, {});
  return FuzzyEngine(std::move(impl));
}

const std::string& FuzzyEngine::source() const {
  return impl_->source;
}
const std::string& FuzzyEngine::name() const {
  return impl_->name;
}
const EngineSpec& FuzzyEngine::spec() const {
  return impl_->spec;
}
std::size_t FuzzyEngine::inputCount() const {
  return impl_->inputs.size();
}
std::size_t FuzzyEngine::outputCount() const {
  return impl_->outputs.size();
}
std::size_t FuzzyEngine::ruleCount() const {
  return impl_->rules.size();
}

ValueRange FuzzyEngine::inputRange(std::size_t input) const {
  const fl::InputVariable* v = impl_->inputs.at(input);
  return {v->getMinimum(), v->getMaximum()};
}

ValueRange FuzzyEngine::outputRange(std::size_t output) const {
  const fl::OutputVariable* v = impl_->outputs.at(output);
  return {v->getMinimum(), v->getMaximum()};
}

double FuzzyEngine::outputDefault(std::size_t output) const {
  return impl_->outputs.at(output)->getDefaultValue();
}

void FuzzyEngine::infer(std::span<const double> inputs, std::span<double> outputs) {
  if (inputs.size() != impl_->inputs.size() || outputs.size() != impl_->outputs.size()) {
    throw std::invalid_argument(impl_->source + ": infer() called with " +
                                std::to_string(inputs.size()) + " inputs and " +
                                std::to_string(outputs.size()) + " outputs");
  }
  const bool finite =
      std::all_of(inputs.begin(), inputs.end(), [](double x) { return std::isfinite(x); });
  if (!finite) {
    // Do not feed NaN to fuzzylite: clear the previous state so traces show nothing fired.
    for (fl::Rule* rule : impl_->rules) rule->deactivate();
    for (std::size_t i = 0; i < outputs.size(); ++i) {
      impl_->outputs[i]->fuzzyOutput()->clear();
      outputs[i] = impl_->outputs[i]->getDefaultValue();
    }
    return;
  }
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    fl::InputVariable* v = impl_->inputs[i];
    v->setValue(std::clamp(inputs[i], v->getMinimum(), v->getMaximum()));
  }
  impl_->engine->process();
  for (std::size_t i = 0; i < outputs.size(); ++i) outputs[i] = impl_->outputs[i]->getValue();
}

void FuzzyEngine::infer(std::span<const double> inputs, std::span<double> outputs,
                        FuzzyTrace& trace) {
  infer(inputs, outputs);
  trace = FuzzyTrace{};
  trace.engine = impl_->name;
  trace.nonFiniteInput =
      !std::all_of(inputs.begin(), inputs.end(), [](double x) { return std::isfinite(x); });
  for (const fl::InputVariable* v : impl_->inputs) {
    FuzzyInputTrace in{v->getName(), v->getValue(), {}};
    for (const fl::Term* t : v->terms()) {
      in.terms.push_back({t->getName(), trace.nonFiniteInput ? 0.0 : t->membership(v->getValue())});
    }
    trace.inputs.push_back(std::move(in));
  }
  for (const fl::Rule* rule : impl_->rules) {
    trace.rules.push_back({rule->getText(), rule->getActivationDegree(), rule->isTriggered()});
  }
  for (std::size_t i = 0; i < impl_->outputs.size(); ++i) {
    const fl::OutputVariable* v = impl_->outputs[i];
    FuzzyOutputTrace out{v->getName(), outputs[i], v->fuzzyOutput()->isEmpty(), {}};
    for (const fl::Term* t : v->terms()) {
      out.terms.push_back({t->getName(), v->fuzzyOutput()->activationDegree(t)});
    }
    trace.outputs.push_back(std::move(out));
  }
}

double FuzzyEngine::inputTermMembership(std::size_t var, std::size_t term, double x) const {
  return impl_->inputTerms.at(var).at(term)->membership(x);
}

double FuzzyEngine::outputTermMembership(std::size_t var, std::size_t term, double x) const {
  return impl_->outputTerms.at(var).at(term)->membership(x);
}

double FuzzyEngine::outputTermActivation(std::size_t output, std::size_t term) const {
  const fl::OutputVariable* v = impl_->outputs.at(output);
  return v->fuzzyOutput()->activationDegree(impl_->outputTerms.at(output).at(term));
}

}  // namespace scorpius::agent
