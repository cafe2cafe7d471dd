// The embedded match as the main job sees it: deterministic, logged, summarised.

#include <gtest/gtest.h>

#include <functional>

#include "monitor/embedded_match.h"
#include "monitor/file_source.h"
#include "monitor/match_report.h"
#include "monitor/sim_setup.h"
#include "protocol/monitor_decoder.h"
#include "protocol/trace_codec.h"
#include "sim/sim_state.h"
#include "test_helpers.h"

namespace scorpius::cli {
namespace {

MatchConfig shortMatch(std::uint64_t seed, double seconds, const std::string& log = {}) {
  MatchConfig c;
  c.params = simParamsFor("").value();
  c.seed = seed;
  c.seconds = seconds;
  c.left = agent::scorpiusTeam("Scorpius", SCORPIUS_ASSET_DIR);
  c.right = agent::baselineTeam("Baseline", SCORPIUS_ASSET_DIR);
  c.logPath = log;
  return c;
}

struct Played {
  std::size_t streamHash = 0;
  std::uint64_t stateHash = 0;
  std::uint64_t cycles = 0;
};

Played play(const MatchConfig& config) {
  auto match = EmbeddedMatch::create(config);
  EXPECT_TRUE(match) << match.error().message;
  Played p;
  if (!match) return p;
  EmbeddedMatchSource source(**match);
  for (SourceItem item = source.next(); item.kind == SourceItem::Kind::Payload;
       item = source.next()) {
    p.streamHash = p.streamHash * 1000003U ^ std::hash<std::string_view>{}(item.payload);
    ++p.cycles;
  }
  p.stateHash = sim::stateHash((*match)->state());
  EXPECT_TRUE((*match)->closeLog());
  return p;
}

TEST(EmbeddedMatch, TheSameSeedGivesTheSameMatchAndAnotherSeedAnother) {
  const Played a = play(shortMatch(7, 4.0));
  const Played b = play(shortMatch(7, 4.0));
  const Played c = play(shortMatch(8, 4.0));
  EXPECT_GT(a.cycles, 200U);  // 4 s of game time plus the kick-off wait
  EXPECT_EQ(a.streamHash, b.streamHash);
  EXPECT_EQ(a.stateHash, b.stateHash);
  EXPECT_NE(a.stateHash, c.stateHash);
}

TEST(EmbeddedMatch, ItsStreamAndItsLogDecodeWithTheRealServersParser) {
  const auto dir = test::scratchDir("match-log");
  const auto log = dir / "sparkmonitor.log";
  auto match = EmbeddedMatch::create(shortMatch(3, 3.0, log.string()));
  ASSERT_TRUE(match) << match.error().message;
  protocol::MonitorDecoder live;
  EmbeddedMatchSource source(**match);
  for (SourceItem item = source.next(); item.kind == SourceItem::Kind::Payload;
       item = source.next()) {
    ASSERT_TRUE(live.decode(item.payload)) << source.where();
  }
  ASSERT_TRUE((*match)->closeLog());
  const Frame last = live.frame();
  EXPECT_EQ(last.players.size(), 22U);
  EXPECT_EQ(last.game.teamLeft, "Scorpius");
  EXPECT_EQ(last.game.teamRight, "Baseline");
  for (const Player& p : last.players) {
    EXPECT_EQ(p.kind, BodyKind::Sphere);
    EXPECT_NE(p.id.side, Side::Unknown);
    EXPECT_GE(p.id.unum, 1);
  }
  auto logged = openFileSource(log);
  ASSERT_TRUE(logged) << logged.error().message;
  protocol::MonitorDecoder replay;
  std::size_t lines = 0;
  for (SourceItem item = (*logged)->next(); item.kind != SourceItem::Kind::End;
       item = (*logged)->next()) {
    ASSERT_EQ(item.kind, SourceItem::Kind::Payload) << item.message;
    ASSERT_TRUE(replay.decode(item.payload)) << (*logged)->where();
    ++lines;
  }
  EXPECT_GT(lines, 10U);
  EXPECT_EQ(replay.frame().players.size(), 22U);
}

TEST(EmbeddedMatch, TheResultJsonNamesBothTeams) {
  auto match = EmbeddedMatch::create(shortMatch(5, 2.0));
  ASSERT_TRUE(match) << match.error().message;
  while (!(*match)->finished()) ASSERT_TRUE((*match)->step());
  const auto j = nlohmann::json::parse(matchResultJson(**match, 5));
  EXPECT_EQ(j["seed"], 5);
  EXPECT_EQ(j["left"]["name"], "Scorpius");
  EXPECT_EQ(j["left"]["kind"], "scorpius");
  EXPECT_EQ(j["right"]["kind"], "baseline");
  EXPECT_GE(j["game_time_s"].get<double>(), 2.0);
}

// TeamConfig::ballPathsInTraces off (what `scorpius match --no-render` does without --traces
// or --roboviz): the same match cycle for cycle, and the same traces but for the empty path.
TEST(EmbeddedMatch, WithoutBallPathsTheTracesAndTheMatchAreTheSame) {
  MatchConfig withPaths = shortMatch(5, 3.0), without = shortMatch(5, 3.0);
  without.left.ballPathsInTraces = without.right.ballPathsInTraces = false;
  auto a = EmbeddedMatch::create(withPaths), b = EmbeddedMatch::create(without);
  ASSERT_TRUE(a && b);
  std::size_t paths = 0, compared = 0;
  while (!(*a)->finished()) {
    ASSERT_TRUE((*a)->step());
    ASSERT_TRUE((*b)->step());
    ASSERT_EQ(sim::stateHash((*a)->state()), sim::stateHash((*b)->state()));
    for (Side side : {Side::Left, Side::Right}) {
      const auto on = (*a)->traces(side), off = (*b)->traces(side);
      ASSERT_EQ(on.size(), off.size());
      for (std::size_t i = 0; i < on.size(); ++i) {
        EXPECT_TRUE(off[i].ballPath_m.empty());
        // 3 s ahead, a point every 0.2 s, the start included.
        if (!on[i].ballPath_m.empty()) {
          EXPECT_EQ(on[i].ballPath_m.size(), 16U);
        }
        paths += !on[i].ballPath_m.empty();
        DecisionTrace stripped = on[i];
        stripped.ballPath_m.clear();
        const auto x = protocol::encodeTrace(stripped), y = protocol::encodeTrace(off[i]);
        ASSERT_TRUE(x && y);
        EXPECT_EQ(*x, *y) << "cycle " << (*a)->state().cycle << " player " << i;
        ++compared;
      }
    }
  }
  EXPECT_TRUE((*b)->finished());  // both end on the same cycle
  EXPECT_GT(paths, 1000U);        // the paths were written where they are on
  EXPECT_GT(compared, 3000U);
  EXPECT_EQ(matchResultJson(**a, 5), matchResultJson(**b, 5));
}

}  // namespace
}  // namespace scorpius::cli
