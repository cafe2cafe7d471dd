// The RoboViz datagram rate limit of the monitor (--roboviz-rate): a token bucket over the
// caller's clock, so a flood is cut to the rate, counted and logged, deterministically.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "monitor/roboviz_receiver.h"

namespace scorpius::cli {
namespace {

// The worked circle of roboviz-drawing-protocol.md section 4.1:
// 01 00 "-3.500" "1.2500" "2.0000" "2.0000" FF FF 00 "L.01.zone\0".
std::vector<std::uint8_t> referenceCircle() {
  std::vector<std::uint8_t> b = {0x01, 0x00};
  for (const char* f : {"-3.500", "1.2500", "2.0000", "2.0000"}) b.insert(b.end(), f, f + 6);
  b.insert(b.end(), {0xff, 0xff, 0x00});
  const std::string set = "L.01.zone";
  b.insert(b.end(), set.begin(), set.end());
  b.push_back(0);
  return b;
}

TEST(DatagramRateLimit, AdmitsABurstOfOneSecondThenTheRate) {
  DatagramRateLimit limit(100);
  int admitted = 0;
  for (int i = 0; i < 250; ++i) admitted += limit.admit(10.0) ? 1 : 0;
  EXPECT_EQ(admitted, 100);  // the burst
  admitted = 0;
  for (int i = 0; i < 250; ++i) admitted += limit.admit(10.25) ? 1 : 0;
  EXPECT_EQ(admitted, 25);  // a quarter second refills 25
  admitted = 0;
  for (int i = 0; i < 500; ++i) admitted += limit.admit(20.0) ? 1 : 0;
  EXPECT_EQ(admitted, 100);     // a long pause refills only the burst
  DatagramRateLimit slow(0.5);  // below 1/s: one datagram, then one every 2 s
  EXPECT_TRUE(slow.admit(0.0));
  EXPECT_FALSE(slow.admit(1.0));
  EXPECT_TRUE(slow.admit(2.0));
  DatagramRateLimit none(0);
  for (int i = 0; i < 1000; ++i) ASSERT_TRUE(none.admit(0.0));
}

// Sends n copies of the reference circle and polls at now_s until all n were read.
void sendAndPoll(UdpSocket& sender, RoboVizReceiver& receiver, int n, double now_s) {
  const auto before = receiver.counters().datagrams + receiver.counters().overRate;
  for (int i = 0; i < n; ++i) {
    ASSERT_TRUE(sender.sendTo("127.0.0.1", receiver.port(), referenceCircle()));
  }
  for (int tries = 0; tries < 400; ++tries) {
    ASSERT_TRUE(receiver.poll(now_s));
    if (receiver.counters().datagrams + receiver.counters().overRate >= before + n) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  FAIL() << "not every datagram arrived";
}

TEST(RoboVizRate, AFloodOverTheRateIsDroppedCountedAndLogged) {
  UdpReceiverOptions options{"127.0.0.1", 0};
  options.maxDatagramsPerSecond = 20;
  auto receiver = RoboVizReceiver::open(options);
  ASSERT_TRUE(receiver) << receiver.error().message;
  auto sender = UdpSocket::bind("127.0.0.1", 0);
  ASSERT_TRUE(sender);
  sendAndPoll(*sender, *receiver, 50, 100.0);
  EXPECT_EQ(receiver->counters().datagrams, 20U);  // parsed: the burst
  EXPECT_EQ(receiver->counters().commands, 20U);
  EXPECT_EQ(receiver->counters().overRate, 30U);
  const auto log = receiver->takeLog();
  ASSERT_FALSE(log.empty());
  EXPECT_NE(log.back().find("dropped 30 datagrams over the rate limit of 20/s"), std::string::npos)
      << log.back();
  // Half a second later half the burst is back; the drawings of what passed are kept.
  sendAndPoll(*sender, *receiver, 30, 100.5);
  EXPECT_EQ(receiver->counters().datagrams, 30U);
  EXPECT_EQ(receiver->counters().overRate, 50U);
  EXPECT_EQ(receiver->sets().sets().count("L.01.zone"), 1U);
}

TEST(RoboVizRate, NoLimitParsesEverything) {
  UdpReceiverOptions options{"127.0.0.1", 0};
  options.maxDatagramsPerSecond = 0;
  auto receiver = RoboVizReceiver::open(options);
  ASSERT_TRUE(receiver) << receiver.error().message;
  auto sender = UdpSocket::bind("127.0.0.1", 0);
  ASSERT_TRUE(sender);
  sendAndPoll(*sender, *receiver, 60, 0.0);
  EXPECT_EQ(receiver->counters().datagrams, 60U);
  EXPECT_EQ(receiver->counters().overRate, 0U);
}

}  // namespace
}  // namespace scorpius::cli
