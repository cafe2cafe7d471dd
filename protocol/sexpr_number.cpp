#include "protocol/sexpr_number.h"

#include <array>
#include <charconv>
#include <string>

namespace scorpius::protocol {
namespace {

// Powers of ten that a double holds exactly: multiplying or dividing an exact mantissa by one
// of them is a single correctly rounded IEEE operation (Clinger's fast path).
constexpr std::array<double, 23> kExactPow10 = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                                1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
constexpr std::uint64_t kMaxExactMantissa = std::uint64_t{1} << 53;

bool isDigit(char c) {
  return c >= '0' && c <= '9';
}

std::optional<double> parseWithFromChars(std::string_view atom) {
  double v = 0.0;
  const char* end = atom.data() + atom.size();
  auto [ptr, ec] = std::from_chars(atom.data(), end, v);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

struct Decimal {
  std::uint64_t mantissa = 0;
  int exponent = 0;   // value = mantissa * 10^exponent
  bool exact = true;  // false when digits were dropped: fall back to from_chars
  bool negative = false;
};

// Reads [-]digits[.digits][e[+-]digits] covering the whole atom.
std::optional<Decimal> scanDecimal(std::string_view atom) {
  Decimal d;
  const char* p = atom.data();
  const char* e = p + atom.size();
  if (p != e && *p == '-') {
    d.negative = true;
    ++p;
  }
  int digits = 0;
  bool anyDigit = false;
  auto takeDigit = [&](char c, bool fraction) {
    anyDigit = true;
    if (d.mantissa == 0 && c == '0') {
      if (fraction) --d.exponent;
      return;
    }
    if (digits < 19) {
      d.mantissa = d.mantissa * 10 + static_cast<std::uint64_t>(c - '0');
      ++digits;
      if (fraction) --d.exponent;
    } else {
      d.exact = false;
      if (!fraction) ++d.exponent;
    }
  };
  while (p != e && isDigit(*p)) takeDigit(*p++, false);
  if (p != e && *p == '.') {
    ++p;
    while (p != e && isDigit(*p)) takeDigit(*p++, true);
  }
  if (!anyDigit) return std::nullopt;
  if (p != e && (*p == 'e' || *p == 'E')) {
    ++p;
    bool expNegative = false;
    if (p != e && (*p == '+' || *p == '-')) expNegative = *p++ == '-';
    if (p == e) return std::nullopt;
    int exp = 0;
    while (p != e && isDigit(*p)) {
      if (exp < 100000) exp = exp * 10 + (*p - '0');
      ++p;
    }
    d.exponent += expNegative ? -exp : exp;
  }
  if (p != e) return std::nullopt;
  return d;
}

}  // namespace

std::optional<double> parseDouble(std::string_view atom) {
  if (double v = 0.0; scanShortDouble(atom, v)) return v;
  const auto d = scanDecimal(atom);
  if (!d) {
    if (atom.empty() || isDigit(atom.back())) return std::nullopt;
    return parseWithFromChars(atom);  // nan, inf, -inf
  }
  if (!d->exact || d->mantissa > kMaxExactMantissa || d->exponent < -22 || d->exponent > 22) {
    return parseWithFromChars(atom);
  }
  const double m = static_cast<double>(d->mantissa);
  const double v = d->exponent < 0 ? m / kExactPow10[static_cast<std::size_t>(-d->exponent)]
                                   : m * kExactPow10[static_cast<std::size_t>(d->exponent)];
  return d->negative ? -v : v;
}

std::optional<float> parseFloat(std::string_view atom) {
  std::size_t p = 0;
  float v = 0.0f;
  if (scanFloatFast(atom.data(), atom.size(), p, v) && p == atom.size()) return v;
  const auto d = parseDouble(atom);
  if (!d) return std::nullopt;
  return static_cast<float>(*d);
}

std::optional<std::int64_t> parseInt(std::string_view atom) {
  std::int64_t v = 0;
  const char* end = atom.data() + atom.size();
  auto [ptr, ec] = std::from_chars(atom.data(), end, v);
  if (ec != std::errc() || ptr != end || atom.empty()) return std::nullopt;
  return v;
}

void appendNumber(std::string& out, double v) {
  std::array<char, 32> buf{};
  auto [ptr, ec] =
      std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::general, 6);
  if (ec != std::errc()) return;  // cannot happen: 32 bytes hold any %g form
  out.append(buf.data(), ptr);
}

}  // namespace scorpius::protocol
