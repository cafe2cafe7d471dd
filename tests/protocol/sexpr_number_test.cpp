// Number atoms in the forms the real server prints (fixtures README section 1.3).
#include "protocol/sexpr_number.h"

#include "protocol/sexpr_reader.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace scorpius::protocol {
namespace {

TEST(SExprNumber, ParsesTheServersForms) {
  EXPECT_DOUBLE_EQ(*parseDouble("-8.74228e-08"), -8.74228e-08);
  EXPECT_DOUBLE_EQ(*parseDouble("6.27999"), 6.27999);
  EXPECT_DOUBLE_EQ(*parseDouble("1"), 1.0);
  EXPECT_DOUBLE_EQ(*parseDouble("0.04"), 0.04);
  EXPECT_DOUBLE_EQ(*parseDouble("13.7201"), 13.7201);
  const double negZero = *parseDouble("-0");
  EXPECT_EQ(negZero, 0.0);
  EXPECT_TRUE(std::signbit(negZero));
  EXPECT_DOUBLE_EQ(*parseDouble("1e+06"), 1e6);
  EXPECT_DOUBLE_EQ(*parseDouble("2.5E-3"), 2.5e-3);
}

TEST(SExprNumber, NanAndInfParseSoCallersCanRejectThem) {
  EXPECT_TRUE(std::isnan(*parseDouble("nan")));
  EXPECT_TRUE(std::isnan(*parseDouble("-nan")));
  EXPECT_TRUE(std::isinf(*parseDouble("inf")));
  EXPECT_TRUE(std::isinf(*parseDouble("-inf")));
}

TEST(SExprNumber, RejectsNonNumbers) {
  for (const char* bad :
       {"", "-", ".", "e5", "1e", "1e+", "1.2.3", "12a", "matLeft", "0x10", "--1", "1 2"}) {
    EXPECT_FALSE(parseDouble(bad).has_value()) << bad;
  }
  EXPECT_FALSE(parseInt("1.5").has_value());
  EXPECT_FALSE(parseInt("").has_value());
  EXPECT_EQ(*parseInt("-12"), -12);
}

// The fast path must agree bit for bit with std::from_chars (correct rounding).
TEST(SExprNumber, MatchesFromCharsOnRandomGFormattedValues) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> exp(-30, 30);
  for (int i = 0; i < 20000; ++i) {
    const double v = mant(rng) * std::pow(10.0, exp(rng));
    for (int digits : {6, 9, 17}) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.*g", digits, v);
      double expected = 0;
      std::from_chars(buf, buf + std::strlen(buf), expected);
      const auto got = parseDouble(buf);
      ASSERT_TRUE(got.has_value()) << buf;
      ASSERT_EQ(*got, expected) << buf;
    }
  }
}

// parseFloat's float fast path must round like a direct decimal-to-float conversion.
TEST(SExprNumber, ParseFloatMatchesFromCharsFloat) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> mant(-1.0, 1.0);
  std::uniform_int_distribution<int> exp(-12, 8);
  for (int i = 0; i < 20000; ++i) {
    const double v = mant(rng) * std::pow(10.0, exp(rng));
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    float expected = 0;
    std::from_chars(buf, buf + std::strlen(buf), expected);
    const auto got = parseFloat(buf);
    ASSERT_TRUE(got.has_value()) << buf;
    ASSERT_EQ(*got, expected) << buf;
  }
  for (const char* bad : {"", "-", ".", "-.", "1.2.3", "x", "1e"}) {
    EXPECT_FALSE(parseFloat(bad).has_value()) << bad;
  }
  EXPECT_TRUE(std::signbit(*parseFloat("-0")));
  EXPECT_EQ(*parseFloat("0.0402764"), 0.0402764f);
  EXPECT_EQ(*parseFloat("-8.74228e-08"), -8.74228e-08f);
  EXPECT_EQ(*parseFloat(".5"), 0.5f);
}

TEST(SExprNumber, AppendsLikeOstreamDefaults) {
  const std::pair<double, const char*> cases[] = {
      {-8.74228e-08, "-8.74228e-08"},
      {-0.0, "-0"},
      {6.279994, "6.27999"},
      {1.0, "1"},
      {0.04, "0.04"},
      {1e6, "1e+06"},
      {123456.0, "123456"},
      {0.0402764, "0.0402764"},
  };
  for (const auto& [v, text] : cases) {
    std::string out;
    appendNumber(out, v);
    EXPECT_EQ(out, text);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", v);
    EXPECT_EQ(out, buf);
  }
}

}  // namespace
}  // namespace scorpius::protocol

namespace scorpius::protocol {
namespace {

// scanShortDouble (parseDouble's first path, the perceptor messages' "%.2f" numbers) must give
// std::from_chars' correctly rounded value bit for bit, including -0.00, and refuse every form
// it does not cover so that the general scan handles it.
TEST(SExprNumber, ShortDecimalsMatchFromCharsBitForBit) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> value(-200.0, 200.0);
  for (int i = 0; i < 200000; ++i) {
    char buf[64];
    const int decimals = i % 6;  // "%.0f" .. "%.5f"
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value(rng) * (i % 3 == 0 ? 1e-3 : 1.0));
    double fast = 0.0, expected = 0.0;
    ASSERT_TRUE(scanShortDouble(buf, fast)) << buf;
    std::from_chars(buf, buf + std::strlen(buf), expected);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(fast), std::bit_cast<std::uint64_t>(expected)) << buf;
  }
  double v = 1.0;
  ASSERT_TRUE(scanShortDouble("-0.00", v));
  EXPECT_TRUE(std::signbit(v) && v == 0.0);
  for (const char* other : {"", "-", ".", "1e5", "1.2.3", "nan", "12x", "1234567890123456"}) {
    EXPECT_FALSE(scanShortDouble(other, v)) << other;
  }
}

// SExprReader::nextShortDouble (the percept reader's numbers) gives the tokens next() gives and,
// exactly when scanShortDouble accepts the atom, scanShortDouble's value: on the numbers of a
// real sphere-agent percept and on atoms that only start like one.
TEST(SExprNumber, NextShortDoubleIsNextWithScanShortDoublesValue) {
  const std::string percept =
      "(time (now 57.74))(GS (sl 0) (sr 0) (t 0.00) (pm BeforeKickOff))(See (G2R (pol 17.55 "
      "-3.00 4.58)) (G1R (pol 17.52 3.81 4.57)) (F1R (pol 18.64 18.46 1.45)) (F2R (pol 18.62 "
      "-20.04 1.73)) (B (pol 8.51 -0.21 -0.11)) (mypos -0.25 0.36 0.04))";
  std::vector<std::string> texts = {percept};
  for (const char* atom : {"-0.00", "12", "-", ".", "1e5", "1.2.3", "nan", "12x", "1.5-",
                           "1234567890123456", "123456789012345", "0.000000000000001", "-.5"}) {
    for (const char* after : {"", " ", ")", "(", "\x01"}) {
      texts.push_back(std::string("(a ") + atom + after + ")");
      texts.push_back(std::string(atom) + after);
    }
  }
  int shortOnes = 0;
  for (const std::string& text : texts) {
    SExprReader plain(text), fused(text);
    for (int k = 0; k < 200; ++k) {
      double v = 7.0;
      bool isShort = false;
      const SExprReader::Token a = plain.next();
      const SExprReader::Token b = fused.nextShortDouble(v, isShort);
      ASSERT_EQ(a, b) << text << " token " << k;
      ASSERT_EQ(plain.offset(), fused.offset()) << text;
      ASSERT_EQ(plain.depth(), fused.depth()) << text;
      if (a == SExprReader::Token::Atom) {
        ASSERT_EQ(plain.atom(), fused.atom()) << text;
        double expected = 0.0;
        ASSERT_EQ(isShort, scanShortDouble(plain.atom(), expected)) << plain.atom();
        if (isShort) {
          ASSERT_EQ(std::bit_cast<std::uint64_t>(v), std::bit_cast<std::uint64_t>(expected))
              << plain.atom();
          ++shortOnes;
        }
      } else {
        ASSERT_FALSE(isShort);
      }
      if (a == SExprReader::Token::End || a == SExprReader::Token::Error) break;
    }
  }
  EXPECT_GT(shortOnes, 30);
}

}  // namespace
}  // namespace scorpius::protocol
