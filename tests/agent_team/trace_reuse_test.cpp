// PlayerBrain::decide writes over last cycle's DecisionTrace, keeping its buffers (a team's
// traces live as long as the match). The content must be what a fresh trace gets: a brain
// writing into one reused trace and a twin brain writing into a new trace every cycle, fed the
// same cycles, give the same trace-file encoding in every cycle.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "agent/play/play_assets.h"
#include "agent/play/player_brain.h"
#include "protocol/trace_codec.h"
#include "selection_world.h"

namespace scorpius::agent {
namespace {

// Cycles that take every path of decide: the ball at our feet with team mates and opponents
// about (shot and pass verdicts, many candidates), a player away from the ball (marking or
// position), the goalie, a kick-off beam, and the first state again.
std::vector<WorldModel> cycles() {
  WorldModel onBall = onTheBall({8.0, 1.0}, {8.3, 1.0});
  add(onBall.teammates, Side::Left, 10, {11.0, -3.0});
  add(onBall.teammates, Side::Left, 11, {12.0, 4.0});
  add(onBall.teammates, Side::Left, 6, {2.0, 0.5});
  add(onBall.opponents, Side::Right, 1, {14.5, 0.0});
  add(onBall.opponents, Side::Right, 4, {10.5, 1.5});
  add(onBall.opponents, Side::Right, 5, {11.0, -1.0});
  WorldModel away = onBall;
  away.self.unum = 4;
  away.me.pos_m = {-6.0, -2.0};
  WorldModel goalie = onBall;
  goalie.self.unum = 1;
  goalie.me.pos_m = {-14.5, 0.0};
  WorldModel beam = onBall;
  beam.playMode = PlayMode::BeforeKickOff;
  std::vector<WorldModel> out{onBall, onBall, away, goalie, beam, onBall, away};
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].cycle = static_cast<Cycle>(100 + i);
    out[i].serverTime_s = 2.0 + 0.02 * static_cast<double>(i);
    out[i].gameTime_s = out[i].serverTime_s;
  }
  return out;
}

void expectSameTraces(const PlaySwitches& switches) {
  auto assets = loadPlayAssets(SCORPIUS_ASSET_DIR, "4_4_2");
  ASSERT_TRUE(assets.ok()) << assets.error().message;
  PlayerBrain reusing(assets.value(), switches), fresh(assets.value(), switches);
  DecisionTrace reused;
  const std::vector<WorldModel> states = cycles();
  for (std::size_t i = 0; i < states.size(); ++i) {
    Action a1, a2;
    DecisionTrace mine;
    reusing.decide(states[i], a1, reused);
    fresh.decide(states[i], a2, mine);
    auto got = protocol::encodeTrace(reused), want = protocol::encodeTrace(mine);
    ASSERT_TRUE(got.ok() && want.ok());
    EXPECT_EQ(got.value(), want.value()) << "cycle " << i << ", action " << mine.action;
    EXPECT_EQ(reused.strategy.firedRules, mine.strategy.firedRules) << "cycle " << i;
    EXPECT_FALSE(mine.action.empty());
  }
}

TEST(TraceReuse, AReusedTraceHoldsWhatAFreshOneDoes) {
  expectSameTraces(PlaySwitches{});
}

TEST(TraceReuse, AlsoForTheBaselineWithoutStrategyRules) {
  expectSameTraces(PlaySwitches{false, false, false, false, false});
}

}  // namespace
}  // namespace scorpius::agent
