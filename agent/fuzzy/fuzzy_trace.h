#pragma once
// FuzzyTrace: what one fuzzy inference saw and concluded, as plain data (no fuzzylite types),
// so DecisionTrace and the strategy overlay can show memberships and fired rules.

#include <string>
#include <vector>

namespace scorpius::agent {

struct FuzzyTermDegree {
  std::string term;     // term name as written in the .fll (e.g. "Danger")
  double degree = 0.0;  // membership (inputs) or aggregated activation (outputs), in [0, 1]
};

struct FuzzyInputTrace {
  std::string name;                    // input variable name (e.g. "BallPosition")
  double value = 0.0;                  // the value used, after clamping into the variable's range
  std::vector<FuzzyTermDegree> terms;  // every term's membership of that value
};

struct FuzzyRuleTrace {
  std::string text;         // the rule as written in the .fll
  double activation = 0.0;  // activation degree in [0, 1]
  bool fired = false;       // activation > 0: the rule contributed to the outputs
};

struct FuzzyOutputTrace {
  std::string name;                    // output variable name (e.g. "PassType")
  double value = 0.0;                  // crisp (defuzzified) value
  bool usedDefault = false;            // no rule fired, so the variable's default was returned
  std::vector<FuzzyTermDegree> terms;  // aggregated activation of each output term
};

struct FuzzyTrace {
  std::string engine;           // engine name from the .fll "Engine:" line
  bool nonFiniteInput = false;  // an input was NaN/inf: outputs are the defaults
  std::vector<FuzzyInputTrace> inputs;
  std::vector<FuzzyRuleTrace> rules;  // in file order, all rule blocks concatenated
  std::vector<FuzzyOutputTrace> outputs;
};

}  // namespace scorpius::agent
