// FuzzyEngine: loading and validating the real rule bases, clear errors for broken copies,
// traces, clones, clamping and non-finite inputs.

#include "agent/fuzzy/fuzzy_engine.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "agent/fuzzy/pass_type_engine.h"
#include "agent/fuzzy/positioning_engine.h"
#include "agent/fuzzy/strategy_engine.h"
#include "fuzzy_test_paths.h"

// fuzzylite 6.0 leaks the partly built expression when Antecedent::load throws on a rule with
// an unknown term (its importer and our re-parse both hit this on the broken copies below).
// The leak is inside the library and only on that error path; LeakSanitizer reads this hook.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:fl::Antecedent::load\n";
}

namespace scorpius::agent {
namespace {

using test::assetPath;

const std::string kPassFll = "fuzzy/pass_type.fll";

struct RuleBase {
  std::string file;
  EngineSpec spec;
  std::size_t rules;
};

std::vector<RuleBase> allRuleBases() {
  return {{"fuzzy/pass_type.fll", PassTypeEngine::spec(), 7},
          {"fuzzy/strategy.fll", StrategyEngine::spec(), 4},
          {"fuzzy/positioning.fll", PositioningEngine::spec(), 4}};
}

TEST(FuzzyEngine, LoadsEveryRuleBaseWithNumericDefaults) {
  for (const RuleBase& rb : allRuleBases()) {
    Result<FuzzyEngine> e = FuzzyEngine::loadFile(assetPath(rb.file), rb.spec);
    ASSERT_TRUE(e.ok()) << e.error().message;
    EXPECT_EQ(e->ruleCount(), rb.rules) << rb.file;
    EXPECT_EQ(e->inputCount(), rb.spec.inputs.size());
    for (std::size_t o = 0; o < e->outputCount(); ++o) {
      EXPECT_TRUE(std::isfinite(e->outputDefault(o))) << rb.file << " output " << o;
    }
  }
}

TEST(FuzzyEngine, PaperRuleOneFiresAloneForBallInDanger) {
  Result<FuzzyEngine> e = FuzzyEngine::loadFile(assetPath(kPassFll), PassTypeEngine::spec());
  ASSERT_TRUE(e.ok()) << e.error().message;
  const std::array<double, 2> in{-12.0, 3.0};
  std::array<double, 2> out{};
  FuzzyTrace trace;
  e->infer(in, out, trace);
  EXPECT_EQ(trace.engine, "PassType");
  ASSERT_EQ(trace.rules.size(), 7U);
  EXPECT_TRUE(trace.rules[0].fired);
  EXPECT_DOUBLE_EQ(trace.rules[0].activation, 1.0);
  EXPECT_EQ(trace.rules[0].text.rfind("if BallPosition is Danger", 0), 0U);
  for (std::size_t r = 1; r < 7; ++r) EXPECT_FALSE(trace.rules[r].fired) << r;
  ASSERT_EQ(trace.inputs.size(), 2U);
  EXPECT_EQ(trace.inputs[0].terms[0].term, "Danger");
  EXPECT_DOUBLE_EQ(trace.inputs[0].terms[0].degree, 1.0);
  // ReceiverSituation 3 m: Normal 1/1.5 of the way down from its 2.5 m peak, Good 1/3 up.
  EXPECT_NEAR(trace.inputs[1].terms[1].degree, (4.0 - 3.0) / 1.5, 1e-12);
  EXPECT_NEAR(trace.inputs[1].terms[2].degree, (3.0 - 2.5) / 1.5, 1e-12);
  EXPECT_FALSE(trace.outputs[0].usedDefault);
  EXPECT_DOUBLE_EQ(trace.outputs[0].terms[0].degree, 1.0);  // Secure
  EXPECT_NEAR(out[0], 0.0, 1e-9);
}

TEST(FuzzyEngine, InputsAreClampedIntoTheirRange) {
  Result<FuzzyEngine> e = FuzzyEngine::loadFile(assetPath(kPassFll), PassTypeEngine::spec());
  ASSERT_TRUE(e.ok()) << e.error().message;
  std::array<double, 2> far{}, edge{};
  e->infer(std::array<double, 2>{100.0, 50.0}, far);
  e->infer(std::array<double, 2>{15.0, 6.0}, edge);
  EXPECT_EQ(far, edge);
}

TEST(FuzzyEngine, NonFiniteInputGivesDefaultsAndNoFiredRule) {
  Result<FuzzyEngine> e = FuzzyEngine::loadFile(assetPath(kPassFll), PassTypeEngine::spec());
  ASSERT_TRUE(e.ok()) << e.error().message;
  std::array<double, 2> out{};
  FuzzyTrace trace;
  e->infer(std::array<double, 2>{-12.0, 3.0}, out);  // leave some rules fired before
  e->infer(std::array<double, 2>{std::nan(""), 3.0}, out, trace);
  EXPECT_TRUE(trace.nonFiniteInput);
  EXPECT_DOUBLE_EQ(out[0], e->outputDefault(0));
  EXPECT_DOUBLE_EQ(out[1], e->outputDefault(1));
  for (const FuzzyRuleTrace& r : trace.rules) EXPECT_FALSE(r.fired);
  EXPECT_TRUE(trace.outputs[0].usedDefault);
}

TEST(FuzzyEngine, CloneIsIndependentAndEqual) {
  Result<FuzzyEngine> e = FuzzyEngine::loadFile(assetPath(kPassFll), PassTypeEngine::spec());
  ASSERT_TRUE(e.ok()) << e.error().message;
  FuzzyEngine c = e->clone();
  std::array<double, 2> a{}, b{};
  e->infer(std::array<double, 2>{1.0, 2.0}, a);
  c.infer(std::array<double, 2>{12.0, 5.0}, b);                  // must not disturb the original
  EXPECT_NEAR(e->outputTermActivation(0, 0), 1.0 / 3.0, 1e-12);  // Safe & Bad at 2 m
  c.infer(std::array<double, 2>{1.0, 2.0}, b);
  EXPECT_EQ(a, b);
}

// Each broken copy must give one line naming the file, the line and the problem.
struct Broken {
  std::string name, from, to, expectText, lineNeedle;
};

TEST(FuzzyEngine, MalformedCopiesGiveOneLineErrorsWithFileAndLine) {
  const std::string good = test::readText(assetPath(kPassFll));
  ASSERT_FALSE(good.empty());
  const std::vector<Broken> cases{
      {"nan_default.fll", "default: 0.300", "default: nan", "has default nan",
       "OutputVariable: MaxAllowedPassError"},
      {"bad_rule.fll", "Safe and ReceiverSituation is Bad", "Safe and ReceiverSituation is Awful",
       "Awful", "ReceiverSituation is Awful"},
      {"no_colon.fll", "term: Normal Triangle 1.000", "term Normal Triangle 1.000",
       "expected a colon", "term Normal Triangle"},
      {"bad_shape.fll", "term: Good Trapezoid 2.500", "term: Good Trapezium 2.500", "Trapezium",
       "Trapezium"},
  };
  for (const Broken& b : cases) {
    const std::string text = test::replaced(good, b.from, b.to);
    ASSERT_FALSE(text.empty()) << b.name;
    const std::string path = test::writeScratch(b.name, text);
    Result<FuzzyEngine> e = FuzzyEngine::loadFile(path, PassTypeEngine::spec());
    ASSERT_FALSE(e.ok()) << b.name;
    const std::string& msg = e.error().message;
    const int line = test::lineContaining(text, b.lineNeedle);
    ASSERT_GT(line, 0);
    EXPECT_EQ(msg.rfind(path + ":" + std::to_string(line) + ": ", 0), 0U) << msg;
    EXPECT_NE(msg.find(b.expectText), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(FuzzyEngine, SpecMismatchNamesTheMissingVariableOrTerm) {
  const std::string good = test::readText(assetPath(kPassFll));
  Result<FuzzyEngine> renamed = FuzzyEngine::loadText(
      test::replaced(good, "InputVariable: ReceiverSituation", "InputVariable: Receiver"),
      "renamed.fll", PassTypeEngine::spec());
  ASSERT_FALSE(renamed.ok());
  // The rules name ReceiverSituation too, so either message is a correct diagnosis.
  EXPECT_NE(renamed.error().message.find("ReceiverSituation"), std::string::npos)
      << renamed.error().message;

  EngineSpec wantsMore = PassTypeEngine::spec();
  wantsMore.outputs[0].terms.push_back("Reckless");
  Result<FuzzyEngine> e = FuzzyEngine::loadText(good, "pass_type.fll", wantsMore);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(
      e.error().message,
      "pass_type.fll:" + std::to_string(test::lineContaining(good, "OutputVariable: PassType")) +
          ": output 'PassType' has no term 'Reckless'");
}

TEST(FuzzyEngine, MissingFileIsReported) {
  Result<FuzzyEngine> e = FuzzyEngine::loadFile("/nonexistent/x.fll", PassTypeEngine::spec());
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().message, "/nonexistent/x.fll: cannot open file");
}

}  // namespace
}  // namespace scorpius::agent
