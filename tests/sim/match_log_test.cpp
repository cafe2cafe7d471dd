// sparkmonitor.log of an embedded match: two runs with one seed give identical logs, another seed
// a different one, and the project's own log reader and monitor decoder accept every line.
// Also the trainer commands' bad input and a refused twelfth player.

#include <filesystem>
#include <fstream>
#include <sstream>

#include "protocol/monitor_decoder.h"
#include "protocol/sparkmonitor_log.h"
#include "sim/match_log.h"
#include "sim/trainer_commands.h"
#include "sim_test_util.h"

namespace scorpius::sim {
namespace {

namespace fs = std::filesystem;

std::string writeMatchLog(std::uint64_t seed, const std::string& name) {
  const SimParams p = testing::paramsWith("embedded");
  SimState s = makeSimState(p, seed);
  const fs::path path = fs::path(SCORPIUS_BINARY_DIR) / name;
  auto log = MatchLog::create(path);
  EXPECT_TRUE(log.ok());
  for (int i = 0; i < 4; ++i)
    testing::placeAgent(p, s, i % 2 ? Side::Right : Side::Left, i / 2 + 1,
                        i % 2 ? 3.0 + i : -3.0 - i, 0.5 * i);
  for (int c = 0; c < 600; ++c) {
    std::vector<AgentCommand> cmds;
    for (AgentSlot a = 0; a < s.agents.size(); ++a) {
      const Eigen::Vector3d to = s.ball.pos_m - s.agents[a].pos_m;
      const double sign = s.agents[a].id.side == Side::Right ? -1.0 : 1.0;
      cmds.push_back({a,
                      {protocol::DriveCommand{sign * 80 * to.x(), sign * 80 * to.y(), 0},
                       protocol::KickCommand{10, 40}}});
    }
    step(p, s, cmds);
    EXPECT_TRUE(log->record(p, s).ok());
  }
  EXPECT_TRUE(log->close().ok());
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(MatchLog, SameSeedSameLogAndTheReaderAcceptsIt) {
  const std::string a = writeMatchLog(11, "sim_log_a.log");
  const std::string b = writeMatchLog(11, "sim_log_b.log");
  const std::string c = writeMatchLog(12, "sim_log_c.log");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  auto reader =
      protocol::SparkMonitorLogReader::open(fs::path(SCORPIUS_BINARY_DIR) / "sim_log_a.log");
  ASSERT_TRUE(reader.ok());
  protocol::MonitorDecoder decoder;
  protocol::LogRecord record;
  int lines = 0;
  while (true) {
    auto more = reader->next(record);
    ASSERT_TRUE(more.ok()) << more.error().message;
    if (!*more) break;
    ASSERT_TRUE(decoder.decode(record.payload).ok()) << record.line;
    ++lines;
  }
  EXPECT_EQ(lines, 60);                       // 600 cycles, one line per 0.2 s
  EXPECT_GE(decoder.stats().fullScenes, 4u);  // first, then every 3 s
  EXPECT_EQ(decoder.frame().players.size(), 4u);
  EXPECT_NE(decoder.game().playMode, PlayMode::BeforeKickOff);
}

TEST(TrainerCommands, AppliedAllOrNothingWithByteErrors) {
  const SimParams p = defaultSimParams();
  SimState s = makeSimState(p, 1);
  const AgentSlot a = testing::placeAgent(p, s, Side::Left, 4, -2, 0);
  std::vector<SimEvent> ev;
  auto ok = applyTrainerCommands(p, s,
                                 "(playMode PlayOn)(ball (pos 1 2 0.042)(vel 0 0 0))(agent (team "
                                 "Left)(unum 4)(pos -5 1 0.22))",
                                 ev);
  ASSERT_TRUE(ok.ok()) << ok.error().message;
  EXPECT_EQ(ok->applied, 3);
  EXPECT_EQ(s.referee.playMode, PlayMode::PlayOn);
  EXPECT_DOUBLE_EQ(s.ball.pos_m.y(), 2.0);
  EXPECT_DOUBLE_EQ(s.agents[a].pos_m.x(), -5.0);
  auto bad = applyTrainerCommands(p, s, "(kickOff Left)(ball (pos 1 x 2))", ev, "monitor 1");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("monitor 1: byte 20"), std::string::npos)
      << bad.error().message;
  EXPECT_EQ(s.referee.playMode, PlayMode::PlayOn);  // nothing applied
  EXPECT_FALSE(applyTrainerCommands(p, s, "(teleport)", ev).ok());
  EXPECT_FALSE(applyTrainerCommands(p, s, "(playMode Nonsense)", ev).ok());
  EXPECT_TRUE(applyTrainerCommands(p, s, "(reqfullstate)", ev)->fullStateRequested);
}

TEST(Init, TwelfthPlayerAndThirdTeamAreRefused) {
  const SimParams p = defaultSimParams();
  SimState s = makeSimState(p, 1);
  auto join = [&](const std::string& team, int unum) {
    const AgentSlot slot = addAgent(s);
    testing::stepWith(p, s, slot, protocol::SceneCommand{"sphere.rsg", -1});
    const auto ev = testing::stepWith(p, s, slot, protocol::InitCommand{unum, team});
    return std::pair(slot, ev);
  };
  for (int u = 1; u <= 11; ++u) join("A", 0);
  EXPECT_EQ(s.warnings.refusedInit, 0u);
  join("A", 0);
  EXPECT_EQ(s.warnings.refusedInit, 1u);
  join("B", 3);
  join("B", 3);  // number taken
  EXPECT_EQ(s.warnings.refusedInit, 2u);
  auto [slot, ev] = join("C", 1);
  EXPECT_EQ(s.warnings.refusedInit, 3u);
  EXPECT_EQ(s.agents[slot].id.unum, 0);
}

}  // namespace
}  // namespace scorpius::sim
