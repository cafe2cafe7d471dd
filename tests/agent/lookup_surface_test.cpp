// LookupSurface agrees with fuzzylite on seeded random points, within the bounds stated in
// docs/fuzzy.md ("Lookup surfaces"), and exactly on the grid nodes.

#include "agent/fuzzy/lookup_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "agent/fuzzy/pass_type_engine.h"
#include "agent/fuzzy/positioning_engine.h"
#include "agent/fuzzy/strategy_engine.h"
#include "fuzzy_test_paths.h"

namespace scorpius::agent {
namespace {

struct Agreement {
  std::vector<double> maxError;  // per channel
};

// Compares every channel at `points` seeded random inputs.
Agreement compare(FuzzyEngine& engine, const LookupSurface& surface, int points,
                  std::uint32_t seed) {
  std::mt19937 rng(seed);
  Agreement a{std::vector<double>(surface.channelCount(), 0.0)};
  std::vector<double> in(engine.inputCount());
  std::vector<double> out(engine.outputCount());
  std::vector<double> channels(surface.channelCount());
  for (int p = 0; p < points; ++p) {
    for (std::size_t i = 0; i < in.size(); ++i) {
      const ValueRange r = engine.inputRange(i);
      in[i] = r.min + (r.max - r.min) * std::generate_canonical<double, 53>(rng);
    }
    engine.infer(in, out);
    surface.evaluate(in, channels);
    for (std::size_t c = 0; c < channels.size(); ++c) {
      double exact = 0.0;
      if (c < out.size()) {
        exact = out[c];
      } else {
        // Find which output/term channel c is.
        for (std::size_t o = 0; o < out.size(); ++o) {
          for (std::size_t t = 0; t < engine.spec().outputs[o].terms.size(); ++t) {
            if (surface.termChannel(o, t) == c) exact = engine.outputTermActivation(o, t);
          }
        }
      }
      a.maxError[c] = std::max(a.maxError[c], std::abs(exact - channels[c]));
    }
  }
  return a;
}

TEST(LookupSurface, PassTypeAgreesWithFuzzylite) {
  Result<PassTypeEngine> e = PassTypeEngine::load(test::assetPath("fuzzy/pass_type.fll"));
  ASSERT_TRUE(e.ok()) << e.error().message;
  const Agreement a = compare(e->engine(), e->surface(), 4000, 20260501U);
  EXPECT_LT(a.maxError[0], 0.05) << "PassType (0..2)";
  EXPECT_LT(a.maxError[1], 0.03) << "MaxAllowedPassError (m)";
  // Activations are min/max of piecewise-linear memberships: bilinear error stays small.
  for (std::size_t c = 2; c < a.maxError.size(); ++c) EXPECT_LT(a.maxError[c], 0.07) << c;

  std::mt19937 rng(7U);
  int disagree = 0;
  for (int p = 0; p < 4000; ++p) {
    const PassTypeInputs in{-15.0 + 30.0 * std::generate_canonical<double, 53>(rng),
                            6.0 * std::generate_canonical<double, 53>(rng)};
    disagree += e->infer(in).type != e->lookup(in).type ? 1 : 0;
  }
  EXPECT_LT(disagree, 40) << "pass type differs on more than 1% of points";
}

TEST(LookupSurface, StrategyAndPositioningAgreeWithFuzzylite) {
  Result<StrategyEngine> s = StrategyEngine::load(test::assetPath("fuzzy/strategy.fll"));
  ASSERT_TRUE(s.ok()) << s.error().message;
  const Agreement as = compare(s->engine(), s->surface(), 4000, 11U);
  EXPECT_LT(as.maxError[0], 0.01) << "Strategy (0..3)";
  for (std::size_t c = 1; c < as.maxError.size(); ++c) EXPECT_LT(as.maxError[c], 1e-9) << c;

  Result<PositioningEngine> p = PositioningEngine::load(test::assetPath("fuzzy/positioning.fll"));
  ASSERT_TRUE(p.ok()) << p.error().message;
  const Agreement ap = compare(p->engine(), p->surface(), 4000, 12U);
  for (std::size_t o = 0; o < 4; ++o) EXPECT_LT(ap.maxError[o], 0.03) << "distance " << o;
}

TEST(LookupSurface, ExactOnGridNodesAndDefaultsForNaN) {
  Result<PassTypeEngine> e = PassTypeEngine::load(test::assetPath("fuzzy/pass_type.fll"));
  ASSERT_TRUE(e.ok()) << e.error().message;
  const LookupSurface& s = e->surface();
  EXPECT_EQ(s.nodeCount(), 121U * 49U);
  for (double x : {-15.0, -7.0, -3.0, 0.25, 7.0, 15.0}) {
    for (double r : {0.0, 1.0, 2.5, 4.0, 6.0}) {
      const PassTypeDecision exact = e->infer({x, r});
      const PassTypeDecision fast = e->lookup({x, r});
      EXPECT_NEAR(exact.passTypeValue, fast.passTypeValue, 1e-12) << x << " " << r;
      EXPECT_NEAR(exact.maxAllowedPassError_m, fast.maxAllowedPassError_m, 1e-12);
    }
  }
  const PassTypeDecision nan = e->lookup({std::nan(""), 1.0});
  EXPECT_EQ(nan.type, PassType::Secure);
  EXPECT_DOUBLE_EQ(nan.maxAllowedPassError_m, 0.3);  // the file's default
}

TEST(LookupSurface, RejectsBadGridShape) {
  Result<PassTypeEngine> e = PassTypeEngine::load(test::assetPath("fuzzy/pass_type.fll"));
  ASSERT_TRUE(e.ok()) << e.error().message;
  const std::array<std::size_t, 1> oneAxis{10};
  EXPECT_THROW((void)LookupSurface::sample(e->engine(), oneAxis), std::invalid_argument);
  const std::array<std::size_t, 2> tooFew{1, 10};
  EXPECT_THROW((void)LookupSurface::sample(e->engine(), tooFew), std::invalid_argument);
}

}  // namespace
}  // namespace scorpius::agent
