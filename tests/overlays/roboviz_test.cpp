// RoboViz wire format against the reference's worked bytes, set/swap semantics, drop rules and
// the UDP receiver on loopback.

#include <gtest/gtest.h>

#include <chrono>
#include <random>
#include <thread>

#include "monitor/roboviz_receiver.h"
#include "protocol/roboviz_scene.h"
#include "protocol/roboviz_wire.h"
#include "roboviz_samples.h"

namespace scorpius::overlays::testing {
namespace {

using namespace scorpius::protocol;

RvShape onlyShape(const Bytes& bytes) {
  const RvDecoded d = decodeRoboVizDatagram(bytes);
  EXPECT_FALSE(d.error) << d.error->message;
  EXPECT_EQ(d.commands.size(), 1U);
  return std::get<RvShape>(d.commands.at(0));
}

TEST(RoboVizWire, F6MatchesTheReferenceTable) {
  const std::vector<std::pair<double, std::string>> table = {
      {0, "0.0000"},       {1.5, "1.5000"},      {12.3456, "12.345"},    {15, "15.000"},
      {123.456, "123.45"}, {9999.5, "9999.5"},   {0.99999996, "1.0000"}, {-1.5, "-1.500"},
      {-0.001, "-0.001"},  {-12.3456, "-12.34"}, {-15, "-15.00"},        {-123.456, "-123.4"},
      {-9999.5, "-9999."}, {-0.00001, "-0.000"}};
  for (const auto& [value, wire] : table) {
    const auto f = formatRoboVizFloat(value);
    EXPECT_EQ(std::string(f.data(), 6), wire) << value;
  }
  EXPECT_EQ(parseRoboVizFloat("-9999."), -9999.0);
  EXPECT_EQ(parseRoboVizFloat(" 1.5  "), 1.5);
  EXPECT_FALSE(parseRoboVizFloat("   nan"));
  EXPECT_FALSE(parseRoboVizFloat("   inf"));
  EXPECT_FALSE(parseRoboVizFloat("1,5000"));  // a decimal comma breaks RoboViz
  EXPECT_FALSE(parseRoboVizFloat(".50000"));
  const auto nan = formatRoboVizFloat(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(std::string(nan.data(), 6), "0.0000");  // senders replace NaN before formatting
}

TEST(RoboVizWire, DecodesTheWorkedBytesOfSection41) {
  const RvShape line = onlyShape(referenceLine());
  EXPECT_EQ(referenceLine().size(), 57U);
  EXPECT_EQ(line.kind, RvShapeKind::Line);
  EXPECT_EQ(line.points[1], Eigen::Vector3d(1, 2, 0.5));
  EXPECT_EQ(line.thickness, 3.0);
  EXPECT_EQ(line.rgba, (std::array<std::uint8_t, 4>{255, 0, 0, 255}));
  EXPECT_EQ(line.set, "L.01.pass");

  const RvShape circle = onlyShape(referenceCircle());
  EXPECT_EQ(referenceCircle().size(), 39U);
  EXPECT_EQ(circle.points[0], Eigen::Vector3d(-3.5, 1.25, 0));
  EXPECT_EQ(circle.size, 2.0);

  const RvShape cone = onlyShape(referenceTriangle());
  EXPECT_EQ(referenceTriangle().size(), 71U);
  ASSERT_EQ(cone.points.size(), 3U);
  EXPECT_EQ(cone.points[2], Eigen::Vector3d(5, -1, 0.01));
  EXPECT_EQ(cone.rgba, (std::array<std::uint8_t, 4>{0, 128, 255, 64}));

  const RvShape text = onlyShape(referenceAnnotation());
  EXPECT_EQ(text.text, "Danger");
  EXPECT_EQ(text.set, "L.01.txt");

  const RvDecoded agent = decodeRoboVizDatagram(referenceAgentAnnotation());
  const auto& a = std::get<RvAgentAnnotation>(agent.commands.at(0));
  EXPECT_EQ(a.agent, (PlayerId{Side::Left, 6}));
  EXPECT_EQ(a.text, "pass->9");
  EXPECT_EQ(decodeRoboVizAgent(0x86), (PlayerId{Side::Right, 7}));
  EXPECT_EQ(decodeRoboVizAgent(0x8A), (PlayerId{Side::Right, 11}));
  EXPECT_EQ(std::get<RvSwap>(decodeRoboVizDatagram(referenceSwapL01()).commands.at(0)).prefix,
            "L.01.");
}

TEST(RoboVizWire, EncoderIsTheInverseAndReproducesTheReferenceBytes) {
  for (const Bytes& bytes : {referenceLine(), referenceCircle(), referenceTriangle(),
                             referenceAnnotation(), referenceAgentAnnotation(), referenceSwapL01(),
                             hexBytes("02 02 86"), hexBytes("03 00 8A")}) {
    const RvDecoded d = decodeRoboVizDatagram(bytes);
    ASSERT_FALSE(d.error);
    ASSERT_EQ(d.commands.size(), 1U);
    auto again = encodeRoboVizCommand(d.commands[0]);
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_EQ(*again, bytes);
  }
}

TEST(RoboVizWire, DatagramsStayWithin512Bytes) {
  const std::vector<Bytes> datagrams = everyShapeDatagrams();
  ASSERT_GE(datagrams.size(), 2U);  // 17 commands do not fit one datagram
  for (const Bytes& d : datagrams) EXPECT_LE(d.size(), kRoboVizDatagramLimit);
  RvShape huge{RvShapeKind::Annotation,
               {Eigen::Vector3d::Zero()},
               0,
               0,
               {},
               std::string(600, 'x'),
               "L.01.txt."};
  const std::vector<RoboVizCommand> one = {huge};
  EXPECT_FALSE(encodeRoboVizDatagrams(one).ok());
}

TEST(RoboVizWire, MalformedDatagramsKeepWhatParsedAndNameTheReason) {
  Bytes badFloat = referenceLine();
  badFloat[8] = 'x';  // inside y1
  Bytes twoThenBad = referenceLine();
  const Bytes circle = referenceCircle();
  twoThenBad.insert(twoThenBad.end(), circle.begin(), circle.end());
  twoThenBad.insert(twoThenBad.end(), {1, 9, 0});  // unknown shape sub-type 9
  const Bytes line = referenceLine();
  const Bytes truncated(line.begin(), line.begin() + 30);
  Bytes noTerminator = referenceAnnotation();
  noTerminator.pop_back();

  EXPECT_EQ(decodeRoboVizDatagram(badFloat).error->reason, RvDropReason::BadFloat);
  EXPECT_EQ(decodeRoboVizDatagram(badFloat).error->offset, 8U);
  const RvDecoded partial = decodeRoboVizDatagram(twoThenBad);
  EXPECT_EQ(partial.commands.size(), 2U);
  EXPECT_EQ(partial.error->reason, RvDropReason::UnknownSubtype);
  EXPECT_EQ(decodeRoboVizDatagram(truncated).error->reason, RvDropReason::Truncated);
  EXPECT_EQ(decodeRoboVizDatagram(noTerminator).error->reason, RvDropReason::MissingTerminator);
  EXPECT_EQ(decodeRoboVizDatagram(hexBytes("07 00")).error->reason, RvDropReason::UnknownType);
  EXPECT_EQ(decodeRoboVizDatagram(hexBytes("00 01 00")).error->reason,
            RvDropReason::UnknownSubtype);  // jstoecker's "set frame": not in stock RoboViz
  EXPECT_NE(decodeRoboVizDatagram(badFloat, "udp").error->message.find("udp:8:"),
            std::string::npos);
}

TEST(RoboVizScene, SwapShowsBackBuffersByPrefix) {
  RoboVizSets sets;
  const auto apply = [&](const Bytes& b) { sets.apply(decodeRoboVizDatagram(b).commands); };
  apply(referenceLine());  // set L.01.pass
  RvShape other = onlyShape(referenceLine());
  other.set = "L.010.pass";  // the prefix gotcha: "L.01" would swap this one as well
  sets.apply(RoboVizCommand(other));
  EXPECT_TRUE(sets.visible().shapes.empty());  // drawn into back buffers only
  apply(referenceSwapL01());                   // "L.01." does not match "L.010.pass"
  ASSERT_EQ(sets.visible().shapes.size(), 1U);
  EXPECT_EQ(sets.visible().shapes[0].set, "L.01.pass");
  sets.apply(RoboVizCommand(RvSwap{"L.01"}));  // matches both: L.01.pass is emptied
  ASSERT_EQ(sets.visible().shapes.size(), 1U);
  EXPECT_EQ(sets.visible().shapes[0].set, "L.010.pass");
  apply(hexBytes("00 00 00 00 00 00"));  // clear all: two swap-alls
  EXPECT_TRUE(sets.visible().shapes.empty());
  apply(referenceAgentAnnotation());
  EXPECT_EQ(sets.visible().agentAnnotations.size(), 1U);
  apply(hexBytes("00 00 00"));  // agent annotations are in no set: a swap keeps them
  EXPECT_EQ(sets.visible().agentAnnotations.size(), 1U);
  apply(hexBytes("02 02 05"));  // clear left #6
  EXPECT_TRUE(sets.visible().agentAnnotations.empty());
}

TEST(RoboVizReceiver, LoopbackCountsAndDropsMalformedDatagramsAndKeepsGoing) {
  auto receiver = cli::RoboVizReceiver::open({"127.0.0.1", 0});
  ASSERT_TRUE(receiver.ok()) << receiver.error().message;
  auto sender = cli::UdpSocket::bind("127.0.0.1", 0);
  ASSERT_TRUE(sender.ok());
  Bytes bad = referenceLine();
  bad[8] = 'x';
  Bytes oversize;
  const Bytes line = referenceLine();
  for (int i = 0; i < 10; ++i) oversize.insert(oversize.end(), line.begin(), line.end());
  const std::vector<Bytes> sent = {bad, hexBytes("09 09"), referenceCircle(), oversize,
                                   referenceSwapL01()};
  for (const Bytes& b : sent) ASSERT_TRUE(sender->sendTo("127.0.0.1", receiver->port(), b).ok());
  std::size_t handled = 0;
  for (int tries = 0; tries < 200 && handled < sent.size(); ++tries) {
    auto n = receiver->poll();
    ASSERT_TRUE(n.ok()) << n.error().message;
    handled += *n;
    if (handled < sent.size()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(handled, sent.size());
  const cli::RoboVizCounters& c = receiver->counters();
  EXPECT_EQ(c.datagrams, 5U);
  EXPECT_EQ(c.droppedDatagrams, 2U);
  EXPECT_EQ(c.byReason[static_cast<std::size_t>(RvDropReason::BadFloat)], 1U);
  EXPECT_EQ(c.byReason[static_cast<std::size_t>(RvDropReason::UnknownType)], 1U);
  EXPECT_EQ(c.oversize, 1U);
  EXPECT_EQ(c.commands, 1U + 10U + 1U);
  const overlays::RoboVizScene scene = receiver->snapshot();
  EXPECT_EQ(scene.shapes.size(), 11U);  // the circle and the ten lines, swapped by "L.01."
  const auto log = receiver->takeLog();
  ASSERT_GE(log.size(), 2U);
  EXPECT_NE(log[0].find("roboviz:8: bad F6 float"), std::string::npos) << log[0];
}

}  // namespace
}  // namespace scorpius::overlays::testing

namespace scorpius::overlays::testing {
namespace {

// Seeded mutations of valid datagrams: every one decodes to commands or a counted
// error, never a crash (run under the asan preset to see memory errors).
TEST(MalformedInput, MutatedDatagramsNeverCrash) {
  std::mt19937 rng(20261213);
  const std::vector<Bytes> seeds = everyShapeDatagrams();
  auto opened = cli::RoboVizReceiver::open({"127.0.0.1", 0});
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  cli::RoboVizReceiver& receiver = *opened;
  for (int i = 0; i < 3000; ++i) {
    Bytes b = seeds[static_cast<std::size_t>(i) % seeds.size()];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) b[rng() % b.size()] = static_cast<std::uint8_t>(rng());
    if (rng() % 3 == 0) b.resize(rng() % b.size());
    receiver.feed(b);
  }
  EXPECT_EQ(receiver.counters().datagrams, 3000U);
  EXPECT_GT(receiver.counters().droppedDatagrams, 0U);
}

}  // namespace
}  // namespace scorpius::overlays::testing
