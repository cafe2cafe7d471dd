// The real sparkmonitor.log (fixtures/README.md section 2.3), plain and gzip, and our writer.
#include "protocol/sparkmonitor_log.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <vector>

#include "fixture_replay.h"

namespace scorpius::protocol {
namespace {

using test::findPlayer;
using test::Replay;

const std::string kLog = test::fixturePath("rcssserver3d-sparkmonitor-sample.log");

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::path(SCORPIUS_BINARY_DIR) / "test-scratch" / "protocol";
  std::filesystem::create_directories(dir);
  return dir / name;
}

// Compresses a file with zlib directly, independent of our writer.
void gzipFile(const std::string& from, const std::filesystem::path& to) {
  const auto text = readTextFile(from);
  ASSERT_TRUE(text.ok());
  gzFile f = gzopen(to.string().c_str(), "wb9");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(gzwrite(f, text->data(), static_cast<unsigned>(text->size())),
            static_cast<int>(text->size()));
  ASSERT_EQ(gzclose(f), Z_OK);
}

class SparkMonitorLog : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { replay_ = new Replay(test::replayLog(kLog)); }
  static void TearDownTestSuite() {
    delete replay_;
    replay_ = nullptr;
  }
  static const test::Snapshot& at(std::size_t i) { return replay_->snapshots.at(i); }
  static Replay* replay_;
};
Replay* SparkMonitorLog::replay_ = nullptr;

TEST_F(SparkMonitorLog, CountsAndFullStates) {
  EXPECT_TRUE(replay_->errors.empty()) << replay_->errors.front();
  ASSERT_EQ(replay_->snapshots.size(), 130u);
  std::set<std::uint64_t> rsg;
  for (const auto& s : replay_->snapshots) {
    if (s.kind == MonitorMessageKind::Full) rsg.insert(s.index);
  }
  EXPECT_EQ(
      rsg, (std::set<std::uint64_t>{0, 16, 25, 26, 29, 32, 35, 36, 51, 66, 81, 96, 111, 114, 115}));
  EXPECT_EQ(replay_->snapshots.size() - rsg.size(), 115u);
  EXPECT_EQ(at(0).topLevel, 36u);
  EXPECT_EQ(at(0).payloadBytes, 4565u);
  // Periodic full states without a scene change come 15-16 records apart.
  for (auto [a, b] : {std::pair{0, 16}, {36, 51}, {51, 66}, {66, 81}, {81, 96}, {96, 111}}) {
    EXPECT_EQ(at(a).topLevel, at(b).topLevel);
    EXPECT_GE(b - a, 15);
    EXPECT_LE(b - a, 16);
  }
}

TEST_F(SparkMonitorLog, RobotsComeAndGo) {
  EXPECT_EQ(at(24).frame.players.size(), 0u);
  EXPECT_EQ(at(25).frame.players.size(), 0u);  // the empty agent container is no robot
  EXPECT_EQ(at(26).frame.players.size(), 1u);
  EXPECT_EQ(at(26).frame.game.teamLeft, "LeftTeam");
  EXPECT_EQ(at(32).frame.game.teamRight, "RightTeam");
  const Frame& four = at(100).frame;
  ASSERT_EQ(four.players.size(), 4u);
  EXPECT_EQ(findPlayer(four, Side::Left, 1)->robotType, 0);
  EXPECT_EQ(findPlayer(four, Side::Left, 2)->robotType, 1);
  EXPECT_EQ(findPlayer(four, Side::Right, 1)->robotType, 0);
  EXPECT_EQ(findPlayer(four, Side::Right, 2)->robotType, 1);
  EXPECT_EQ(at(114).frame.players.size(), 4u);
  EXPECT_EQ(at(115).frame.players.size(), 0u);
  EXPECT_EQ(at(115).topLevel, 36u);
  EXPECT_EQ(at(129).frame.game.teamLeft, "LeftTeam");  // names stay reported
  const Player* r1 = findPlayer(at(32).frame, Side::Right, 1);
  ASSERT_NE(r1, nullptr);
  EXPECT_NEAR(r1->pos_m.x(), 14.2, 0.01);
  EXPECT_NEAR(r1->pos_m.y(), 9.2, 0.01);
  EXPECT_NEAR(findPlayer(at(33).frame, Side::Right, 1)->pos_m.x(), 1.981, 1e-3);
}

TEST_F(SparkMonitorLog, PlayModesAsLoggedWithTheirLoss) {
  for (const auto& s : replay_->snapshots) {
    EXPECT_EQ(s.frame.game.playMode, s.index < 66 ? PlayMode::BeforeKickOff : PlayMode::KickOffLeft)
        << "record " << s.index;
    if (s.index <= 60) {
      EXPECT_EQ(s.frame.game.time_s, 0.0);
    }
  }
  // Time runs before any play_mode change is logged: a replayer must not invent it.
  EXPECT_DOUBLE_EQ(at(61).frame.game.time_s, 0.12);
  EXPECT_EQ(at(61).frame.game.playMode, PlayMode::BeforeKickOff);
  EXPECT_DOUBLE_EQ(at(129).frame.game.time_s, 13.7201);
  // R1's kick-off push first shows in the full state of record 66.
  EXPECT_NEAR(findPlayer(at(65).frame, Side::Right, 1)->pos_m.x(), 1.981, 1e-3);
  EXPECT_NEAR(findPlayer(at(66).frame, Side::Right, 1)->pos_m.x(), 2.5, 1e-3);
  EXPECT_NEAR(findPlayer(at(66).frame, Side::Right, 1)->pos_m.y(), 0.953, 1e-3);
}

TEST_F(SparkMonitorLog, BallIsPushedThenRollsAndSettles) {
  const Eigen::Vector3d pushed = at(66).frame.ball.pos_m;
  EXPECT_NEAR(pushed.x(), 0.076, 1e-3);
  EXPECT_NEAR(pushed.y(), 0.234, 1e-3);
  EXPECT_NEAR(pushed.z(), 0.055, 1e-3);
  EXPECT_NE(at(67).frame.ball.pos_m.x(), pushed.x());
  // It rolls towards -x; the speed decays, so the steps shrink.
  double lastStep = 1e9;
  for (std::size_t i = 68; i < 90; ++i) {
    const double step = (at(i).frame.ball.pos_m - at(i - 1).frame.ball.pos_m).head<2>().norm();
    EXPECT_LE(at(i).frame.ball.pos_m.x(), at(i - 1).frame.ball.pos_m.x() + 1e-6);
    EXPECT_LE(step, lastStep + 1e-3) << "record " << i;
    lastStep = step;
  }
  EXPECT_NEAR(at(114).frame.ball.pos_m.x(), -1.238, 1e-3);
  EXPECT_NEAR(at(114).frame.ball.pos_m.y(), 0.431, 1e-3);
}

TEST(SparkMonitorLogGzip, ReadsTheSameRecordsCompressed) {
  const auto gz = scratch("sparkmonitor-sample.log.gz");
  gzipFile(kLog, gz);
  auto plain = SparkMonitorLogReader::open(kLog);
  auto packed = SparkMonitorLogReader::open(gz);
  ASSERT_TRUE(plain.ok() && packed.ok());
  EXPECT_FALSE(plain->compressed());
  EXPECT_TRUE(packed->compressed());
  LogRecord a, b;
  std::size_t n = 0;
  for (;;) {
    auto ma = plain->next(a);
    auto mb = packed->next(b);
    ASSERT_TRUE(ma.ok() && mb.ok());
    ASSERT_EQ(*ma, *mb);
    if (!*ma) break;
    ASSERT_EQ(std::string(a.payload), std::string(b.payload));
    EXPECT_EQ(a.line, b.line);
    ++n;
  }
  EXPECT_EQ(n, 130u);
  const Replay r = test::replayLog(gz.string());
  EXPECT_TRUE(r.errors.empty());
  ASSERT_EQ(r.snapshots.size(), 130u);
  EXPECT_DOUBLE_EQ(r.snapshots.back().frame.game.time_s, 13.7201);
}

TEST(SparkMonitorLogGzip, ACutGzipStreamEndsWithAnErrorNotAHang) {
  const auto gz = scratch("cut.log.gz");
  gzipFile(kLog, gz);
  std::filesystem::resize_file(gz, std::filesystem::file_size(gz) / 2);
  auto reader = SparkMonitorLogReader::open(gz);
  ASSERT_TRUE(reader.ok());
  LogRecord rec;
  std::size_t records = 0, errors = 0;
  for (int guard = 0; guard < 1000; ++guard) {
    auto more = reader->next(rec);
    if (!more) {
      ++errors;
      EXPECT_NE(more.error().message.find(gz.string() + ":"), std::string::npos);
      continue;
    }
    if (!*more) break;
    ++records;
  }
  EXPECT_GT(records, 10u);
  EXPECT_LT(records, 130u);
  EXPECT_GE(errors, 1u);
}

TEST(SparkMonitorLogReader, ATruncatedLastLineIsAnErrorWithItsLineNumber) {
  const auto text = readTextFile(kLog);
  ASSERT_TRUE(text.ok());
  const auto path = scratch("truncated.log");
  const std::size_t cut = text->size() - 100;  // inside the last (336-byte) record
  std::ofstream(path, std::ios::binary) << text->substr(0, cut);
  auto reader = SparkMonitorLogReader::open(path);
  ASSERT_TRUE(reader.ok());
  LogRecord rec;
  for (int i = 0; i < 129; ++i) ASSERT_TRUE(*reader->next(rec));
  auto last = reader->next(rec);
  ASSERT_FALSE(last.ok());
  EXPECT_EQ(last.error().message.rfind(path.string() + ":130: record cut short", 0), 0u)
      << last.error().message;
  auto end = reader->next(rec);
  ASSERT_TRUE(end.ok());
  EXPECT_FALSE(*end);
}

TEST(SparkMonitorLogReader, SplitsRoboVizDrawingsAndSkipsBlankLines) {
  const auto path = scratch("roboviz.log");
  std::ofstream(path, std::ios::binary)
      << "[0, 0, 0, 0, 0, 0][2, 1, -127, 0]((time 1))(RDS 0 1)()\n\n((time 2))(RDS 0 1)()\r\n";
  auto reader = SparkMonitorLogReader::open(path);
  ASSERT_TRUE(reader.ok());
  LogRecord rec;
  ASSERT_TRUE(*reader->next(rec));
  EXPECT_EQ(rec.drawings, "[0, 0, 0, 0, 0, 0][2, 1, -127, 0]");
  EXPECT_EQ(rec.payload, "((time 1))(RDS 0 1)()");
  ASSERT_TRUE(*reader->next(rec));
  EXPECT_EQ(rec.line, 3u);
  EXPECT_EQ(rec.payload, "((time 2))(RDS 0 1)()");
  EXPECT_FALSE(*reader->next(rec));
}

TEST(SparkMonitorLogReader, OverLongLinesAreRefusedAndSkipped) {
  const auto path = scratch("long.log");
  std::ofstream(path, std::ios::binary) << std::string(5000, '(') << "\n((time 3))(RDS 0 1)()\n";
  auto reader = SparkMonitorLogReader::open(path, 1000);
  ASSERT_TRUE(reader.ok());
  LogRecord rec;
  auto first = reader->next(rec);
  ASSERT_FALSE(first.ok());
  EXPECT_NE(first.error().message.find(":1: line longer than 1000 bytes"), std::string::npos);
  ASSERT_TRUE(*reader->next(rec));
  EXPECT_EQ(rec.payload, "((time 3))(RDS 0 1)()");
}

// The read chunk follows the file's size: the 474,528-byte fixture gets the full 256 KiB, its
// last three records alone (about 1 KiB) get 4 KiB, and both read the same bytes.
TEST(SparkMonitorLogReader, ASmallLogGetsASmallBufferAndTheSameRecords) {
  const auto text = readTextFile(kLog);
  ASSERT_TRUE(text.ok());
  auto whole = SparkMonitorLogReader::open(kLog);
  ASSERT_TRUE(whole.ok());
  std::vector<std::string> payloads;
  LogRecord rec;
  while (*whole->next(rec)) payloads.emplace_back(rec.payload);
  ASSERT_EQ(payloads.size(), 130u);
  EXPECT_EQ(whole->bufferBytes(), std::size_t{256} * 1024);

  std::size_t tail = text->size() - 1;  // the last three lines, each ending in '\n'
  for (int i = 0; i < 3; ++i) tail = text->rfind('\n', tail - 1);
  const auto path = scratch("tail3.log");
  std::ofstream(path, std::ios::binary) << text->substr(tail + 1);
  ASSERT_LT(std::filesystem::file_size(path), 4096u);
  auto small = SparkMonitorLogReader::open(path);
  ASSERT_TRUE(small.ok());
  EXPECT_EQ(small->bufferBytes(), 4096u);
  for (std::size_t i = 127; i < 130; ++i) {
    ASSERT_TRUE(*small->next(rec));
    EXPECT_EQ(rec.payload, payloads[i]) << "record " << i;
  }
  EXPECT_FALSE(*small->next(rec));
  EXPECT_EQ(small->bufferBytes(), 4096u);
}

// A small gzip file can hold a line many times its chunk: the fixture's 130 records joined into
// one 474 KB line compress to 38 KiB (a 64 KiB read chunk), and the line buffer grows until it
// holds the line whole.
TEST(SparkMonitorLogGzip, ALineFarLongerThanTheCompressedFileGrowsTheBuffer) {
  const auto text = readTextFile(kLog);
  ASSERT_TRUE(text.ok());
  std::string joined = *text;
  std::replace(joined.begin(), joined.end(), '\n', ' ');
  const std::string last = "((time 3))(RDS 0 1)()";
  const auto flat = scratch("joined.log");
  std::ofstream(flat, std::ios::binary) << joined << "\n" << last << "\n";
  const auto gz = scratch("joined.log.gz");
  gzipFile(flat.string(), gz);
  ASSERT_LT(std::filesystem::file_size(gz), std::size_t{128} * 1024);
  auto reader = SparkMonitorLogReader::open(gz);
  ASSERT_TRUE(reader.ok());
  EXPECT_TRUE(reader->compressed());
  const std::size_t chunk = reader->bufferBytes();
  EXPECT_LT(chunk, std::size_t{256} * 1024);
  LogRecord rec;
  ASSERT_TRUE(*reader->next(rec));
  EXPECT_EQ(rec.payload, joined);
  EXPECT_GE(reader->bufferBytes(), joined.size());
  ASSERT_TRUE(*reader->next(rec));
  EXPECT_EQ(rec.line, 2u);
  EXPECT_EQ(rec.payload, last);
  EXPECT_FALSE(*reader->next(rec));
}

TEST(SparkMonitorLogReader, MissingFileIsAClearError) {
  auto reader = SparkMonitorLogReader::open("/nonexistent/sparkmonitor.log");
  ASSERT_FALSE(reader.ok());
  EXPECT_EQ(reader.error().message.rfind("/nonexistent/sparkmonitor.log: cannot open", 0), 0u);
}

TEST(SparkMonitorLogWriter, WritesPlainAndGzipThatReadBackIdentically) {
  const auto text = readTextFile(kLog);
  ASSERT_TRUE(text.ok());
  for (bool gzip : {false, true}) {
    const auto path = scratch(gzip ? "written.log.gz" : "written.log");
    auto writer = SparkMonitorLogWriter::create(path, gzip);
    ASSERT_TRUE(writer.ok());
    auto reader = SparkMonitorLogReader::open(kLog);
    LogRecord rec;
    while (*reader->next(rec)) ASSERT_TRUE(writer->write(rec.payload).ok());
    EXPECT_FALSE(writer->write("(a)\n(b)").ok());
    ASSERT_TRUE(writer->close().ok());
    EXPECT_EQ(writer->linesWritten(), 130u);
    if (!gzip) {
      EXPECT_EQ(*readTextFile(path), *text);  // byte for byte the server's file
    } else {
      EXPECT_LT(std::filesystem::file_size(path), text->size() / 4);
      const Replay r = test::replayLog(path.string());
      EXPECT_EQ(r.snapshots.size(), 130u);
    }
  }
}

}  // namespace
}  // namespace scorpius::protocol
