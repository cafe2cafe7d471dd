#pragma once
// Number atoms as SimSpark prints them (C++ ostream defaults, %g with 6 significant digits):
// "1", "-0", "0.04", "6.27999", "-8.74228e-08". NaN and infinities parse to their values so
// callers can reject them with a message that names the place (simspark-protocols.md section 1).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace scorpius::protocol {

// The whole atom must be a number; returns nullopt otherwise. "nan", "inf", "-inf" are accepted
// and give non-finite values: use std::isfinite to reject them where they are not allowed.
std::optional<double> parseDouble(std::string_view atom);
std::optional<float> parseFloat(std::string_view atom);
std::optional<std::int64_t> parseInt(std::string_view atom);

// The whole atom as [-]digits[.digits] with at most 15 digits (the "%.2f" numbers of perceptor
// messages): the exact mantissa divided once by an exact power of ten, correctly rounded, so
// the value is parseDouble's. False for any other form (parseDouble handles those).
inline bool scanShortDouble(std::string_view atom, double& value) {
  static constexpr double kPow10[16] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  std::size_t i = 0;
  const bool negative = !atom.empty() && atom[0] == '-';
  i += negative ? 1 : 0;
  std::uint64_t m = 0;
  int digits = 0;
  int fraction = -1;  // digits after the '.', -1 before it
  for (; i < atom.size(); ++i) {
    const char c = atom[i];
    if (c >= '0' && c <= '9') {
      m = m * 10 + static_cast<std::uint64_t>(c - '0');
      ++digits;
      fraction += fraction >= 0 ? 1 : 0;
    } else if (c == '.' && fraction < 0) {
      fraction = 0;
    } else {
      return false;
    }
  }
  if (digits == 0 || digits > 15) return false;
  const double v = static_cast<double>(m) / kPow10[fraction < 0 ? 0 : fraction];
  value = negative ? -v : v;
  return true;
}

// Scans [-]digits[.digits][e[+-]digits] from s[p] with at most 7 significant digits and a
// decimal exponent within +-22, advancing p past it; false (p unspecified) for any other form.
// The mantissa is exact, so one scaling by an exact power of ten rounds correctly: float
// arithmetic up to 10^10, double arithmetic and a cast beyond. The SLTs and sSc of monitor
// messages are floats printed with 6 digits, so nearly all of them take this path.
inline bool scanFloatFast(const char* s, std::size_t n, std::size_t& p, float& value) {
  static constexpr float kPow10f[11] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f,
                                        1e6f, 1e7f, 1e8f, 1e9f, 1e10f};
  static constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const bool negative = p < n && s[p] == '-';
  p += negative ? 1 : 0;
  std::uint32_t m = 0;
  int digits = 0;
  int exponent = 0;
  bool any = false;
  bool fraction = false;
  for (; p < n; ++p) {
    const char c = s[p];
    if (c >= '0' && c <= '9') {
      m = m * 10 + static_cast<std::uint32_t>(c - '0');
      digits += m != 0 ? 1 : 0;
      exponent -= fraction ? 1 : 0;
      any = true;
      if (digits > 7) return false;
    } else if (c == '.' && !fraction) {
      fraction = true;
    } else {
      break;
    }
  }
  if (!any) return false;
  if (p < n && (s[p] == 'e' || s[p] == 'E')) {
    ++p;
    const bool expNegative = p < n && s[p] == '-';
    p += (p < n && (s[p] == '-' || s[p] == '+')) ? 1 : 0;
    int e = 0;
    const std::size_t expStart = p;
    for (; p < n && s[p] >= '0' && s[p] <= '9' && e < 1000; ++p) e = e * 10 + (s[p] - '0');
    if (p == expStart) return false;
    exponent += expNegative ? -e : e;
  }
  float v = 0.0f;
  if (exponent >= -10 && exponent <= 10) {
    const auto f = static_cast<float>(m);
    v = exponent < 0 ? f / kPow10f[-exponent] : f * kPow10f[exponent];
  } else if (exponent >= -22 && exponent <= 22) {
    const auto d = static_cast<double>(m);
    v = static_cast<float>(exponent < 0 ? d / kPow10[-exponent] : d * kPow10[exponent]);
  } else {
    return false;
  }
  value = negative ? -v : v;
  return true;
}

// Appends v as C++ ostream would print it by default (printf "%g", 6 significant digits).
void appendNumber(std::string& out, double v);

}  // namespace scorpius::protocol
