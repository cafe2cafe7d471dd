// 4-byte big-endian framing and the incremental assembler (simspark-protocols.md section 1).
#include "protocol/framing.h"

#include <gtest/gtest.h>

#include <string>

namespace scorpius::protocol {
namespace {

TEST(Framing, EncodesBigEndianLength) {
  auto frame = encodeFrame("(kickOff Left)");
  ASSERT_TRUE(frame.ok());
  ASSERT_EQ(frame->size(), 18u);
  EXPECT_EQ(std::string(frame->data(), 4), std::string("\0\0\0\x0e", 4));
  EXPECT_EQ(frame->substr(4), "(kickOff Left)");
  EXPECT_EQ(decodeFrameLength("\x01\x02\x03\x04"), 0x01020304u);
  EXPECT_EQ(decodeFrameLength("\xff\xff\xff\xff"), 0xffffffffu);
}

TEST(Framing, AssemblesPayloadsFedByteByByte) {
  std::string stream;
  ASSERT_TRUE(appendFrame(stream, "((time 0))(RDS 0 1)()").ok());
  ASSERT_TRUE(appendFrame(stream, "").ok());
  ASSERT_TRUE(appendFrame(stream, std::string(70000, 'x')).ok());
  FrameAssembler a;
  std::vector<std::string> got;
  std::string payload;
  for (char c : stream) {
    ASSERT_TRUE(a.feed(std::string_view(&c, 1)).ok());
    while (a.pop(payload)) got.push_back(payload);
  }
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], "((time 0))(RDS 0 1)()");
  EXPECT_EQ(got[1], "");
  EXPECT_EQ(got[2].size(), 70000u);
  EXPECT_EQ(a.pendingBytes(), 0u);
  EXPECT_EQ(a.framesPopped(), 3u);
}

TEST(Framing, KeepsAPartialFrameAsPending) {
  std::string stream;
  ASSERT_TRUE(appendFrame(stream, "(abc)").ok());
  FrameAssembler a;
  ASSERT_TRUE(a.feed(std::string_view(stream).substr(0, 6)).ok());
  std::string payload;
  EXPECT_FALSE(a.pop(payload));
  EXPECT_EQ(a.pendingBytes(), 6u);
}

TEST(Framing, RefusesAHugeLengthPrefixAtOnce) {
  std::string stream;
  ASSERT_TRUE(appendFrame(stream, "(ok)").ok());
  stream += std::string("\xff\xff\xff\xf0", 4);
  FrameAssembler a(kDefaultMaxFrameBytes, "127.0.0.1:3200");
  Status s = a.feed(stream);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().message,
            "127.0.0.1:3200: byte 8: message 1: length prefix 4294967280 exceeds the cap of "
            "67108864 bytes");
  std::string payload;
  EXPECT_TRUE(a.pop(payload));  // the good frame before it is still delivered
  EXPECT_EQ(payload, "(ok)");
  EXPECT_FALSE(a.pop(payload));
  EXPECT_FALSE(a.feed("more").ok());
  a.reset();
  EXPECT_TRUE(a.feed(stream.substr(0, 8)).ok());
  EXPECT_TRUE(a.pop(payload));
}

TEST(Framing, HonoursASmallCap) {
  std::string stream;
  ASSERT_TRUE(appendFrame(stream, std::string(100, 'a')).ok());
  FrameAssembler a(99);
  EXPECT_FALSE(a.feed(stream.substr(0, 4)).ok());
}

}  // namespace
}  // namespace scorpius::protocol
