// "%.2f" numbers of the perceptor text and their read-back values (fixed_number.h).

#include "protocol/fixed_number.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string_view>

#include "protocol/sexpr_number.h"

namespace scorpius::protocol {
namespace {

// True where writeFixed trusts v * 100 rounded to the nearest integer: the product's own
// rounding error (half an ulp) is far below the 1e-6 margin to a tie, and |v * 100| <= 1e15
// keeps the cents exact in a double and in a uint64.
bool centsAreExact(double v, double scaled, double rounded) {
  return std::isfinite(v) && std::abs(scaled) <= 1e15 &&
         std::abs(std::abs(scaled - rounded) - 0.5) >= 1e-6;
}

}  // namespace

char* writeFixed(char* at, double v) {
  const double scaled = v * 100.0;
  const double rounded = std::nearbyint(scaled);
  if (!centsAreExact(v, scaled, rounded)) {
    const int n = std::snprintf(at, kFixedMax, "%.2f", v);
    return at + std::min(static_cast<std::size_t>(n), kFixedMax - 1);
  }
  if (std::signbit(v)) *at++ = '-';
  const auto cents = static_cast<std::uint64_t>(std::abs(rounded));
  char digits[24];
  int n = 0;
  std::uint64_t w = cents / 100;
  const std::uint64_t frac = cents % 100;
  do {
    digits[n++] = static_cast<char>('0' + w % 10);
    w /= 10;
  } while (w > 0);
  while (n > 0) *at++ = digits[--n];
  *at++ = '.';
  *at++ = static_cast<char>('0' + frac / 10);
  *at++ = static_cast<char>('0' + frac % 10);
  return at;
}

bool fixedImage(double v, double& image) {
  if (!std::isfinite(v)) return false;
  const double scaled = v * 100.0;
  const double rounded = std::nearbyint(scaled);
  if (centsAreExact(v, scaled, rounded)) {
    // The text is [-]W.FF with cents = W * 100 + FF below 2^53: scanShortDouble (up to 15
    // digits) divides the exact cents once by 100, and from_chars (16 digits) rounds the same
    // quotient correctly, so both give this one correctly rounded division.
    const double magnitude = std::abs(rounded) / 100.0;
    image = std::signbit(v) ? -magnitude : magnitude;
    return true;
  }
  char text[kFixedMax];
  const std::string_view atom(text, static_cast<std::size_t>(writeFixed(text, v) - text));
  if (scanShortDouble(atom, image)) return true;  // the readers' order of conversions
  const auto parsed = parseDouble(atom);
  if (!parsed || !std::isfinite(*parsed)) return false;
  image = *parsed;
  return true;
}

}  // namespace scorpius::protocol
