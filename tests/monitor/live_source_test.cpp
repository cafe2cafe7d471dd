// The live monitor client against a tiny loopback server that replays the real monitor capture
// with the real framing, stops mid-message, vanishes and comes back.

#include <gtest/gtest.h>

#include <sstream>

#include "fixture_server.h"
#include "monitor/live_source.h"
#include "monitor/render_loop.h"
#include "protocol/capture_reader.h"
#include "render/png_writer.h"
#include "test_helpers.h"

namespace scorpius::cli {
namespace {

std::vector<std::string> capturedPayloads(std::size_t from, std::size_t to) {
  auto capture = protocol::readMonitorCapture(test::fixture("rcssserver3d-monitor-sample.txt"));
  EXPECT_TRUE(capture) << capture.error().message;
  std::vector<std::string> out;
  for (std::size_t i = from; i < to && capture; ++i) out.push_back(capture->messages[i].payload);
  return out;
}

LiveOptions fastLive(int port) {
  LiveOptions live;
  live.endpoint = {"127.0.0.1", port};
  live.connectTimeout = std::chrono::milliseconds(500);
  // Long enough that a loaded machine (the sanitizer run beside another build) brings the
  // fixture server's second session up inside it; the test ends after one such wait.
  live.reconnectFor = std::chrono::milliseconds(3000);
  live.silenceTimeout = std::chrono::milliseconds(3000);
  return live;
}

TEST(LiveSource, SurvivesAServerThatDiesMidMessageAndReturns) {
  test::FixtureServer server;
  test::ServerSession first;
  first.payloads = capturedPayloads(0, 61);  // empty field, joins, beams: RSG at 0
  first.cutPayload = capturedPayloads(61, 62).front();
  first.cutLastAfterBytes = 100;   // the server dies 100 bytes into message 61
  first.gapBeforeReturn_ms = 300;  // and its port is closed for a while
  test::ServerSession second;
  second.payloads = capturedPayloads(275, 300);  // 275 is a full state (reqfullstate)
  server.serve({first, second});

  LiveOptions live = fastLive(server.port());
  live.commands = {"(kickOff Left)"};
  LiveServerSource source(live, [] { return false; });
  const auto out = test::scratchDir("live-reconnect");
  RenderRunOptions o;
  o.render.width = 160;
  o.render.height = 90;
  o.render.assetDir = SCORPIUS_ASSET_DIR;
  o.sink.dir = out;
  o.sink.fsyncEachFile = false;
  std::ostringstream log;
  const auto run = renderStream(
      source, o, [] { return false; }, log);
  server.join();
  ASSERT_TRUE(run) << run.error().message;
  EXPECT_EQ(run->payloads, 61U + 25U);
  EXPECT_EQ(run->framesWritten, 61U + 25U);
  EXPECT_EQ(source.connects(), 2);
  EXPECT_NE(log.str().find("mid-message"), std::string::npos) << log.str();
  EXPECT_NE(run->fatal.find("gave up reconnecting"), std::string::npos) << run->fatal;
  EXPECT_EQ(run->last.scoreLeft, 2);  // message 299 carries the trainer's 2:1
  EXPECT_EQ(run->last.scoreRight, 1);
  for (const auto& f : test::pngFiles(out)) {
    ASSERT_TRUE(render::decodePng(f)) << f;
  }
  EXPECT_TRUE(test::temporaryFiles(out).empty());
  const std::string sent = server.received();
  EXPECT_NE(sent.find("(kickOff Left)"), std::string::npos);
  EXPECT_EQ(sent.substr(0, 4), std::string("\0\0\0\x0e", 4));  // framed: 14 bytes follow
}

TEST(LiveSource, NoServerGivesAOneLineErrorNamingTheEndpoint) {
  int port = 0;
  {
    test::FixtureServer server;  // take a free port, then close it again
    port = server.port();
  }
  LiveOptions live = fastLive(port);
  live.reconnectFor = std::chrono::milliseconds(300);
  LiveServerSource source(live, [] { return false; });
  const SourceItem item = source.next();
  ASSERT_EQ(item.kind, SourceItem::Kind::End);
  EXPECT_NE(item.message.find("127.0.0.1:" + std::to_string(port)), std::string::npos)
      << item.message;
  EXPECT_EQ(item.message.find('\n'), std::string::npos);
}

TEST(LiveSource, AStopRequestEndsTheWaitPromptly) {
  LiveOptions live = fastLive(1);  // nothing listens on port 1
  live.reconnectFor = std::chrono::milliseconds(60000);
  int calls = 0;
  LiveServerSource source(live, [&] { return ++calls > 3; });
  const SourceItem item = source.next();
  EXPECT_EQ(item.kind, SourceItem::Kind::End);
  EXPECT_TRUE(item.message.empty());
}

}  // namespace
}  // namespace scorpius::cli
