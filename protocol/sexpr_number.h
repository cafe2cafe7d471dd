#pragma once
// Number atoms as SimSpark prints them (C++ ostream defaults, %g with 6 significant digits):
// "1", "-0", "0.04", "6.27999", "-8.74228e-08". NaN and infinities parse to their values so
// callers can reject them with a message that names the place (simspark-protocols.md section 1).

#include <cstdint>
#include <optional>
#include <string_view>

namespace scorpius::protocol {

// The whole atom must be a number; returns nullopt otherwise. "nan", "inf", "-inf" are accepted
// and give non-finite values: use std::isfinite to reject them where they are not allowed.
std::optional<double> parseDouble(std::string_view atom);
std::optional<float> parseFloat(std::string_view atom);
std::optional<std::int64_t> parseInt(std::string_view atom);

// Appends v as C++ ostream would print it by default (printf "%g", 6 significant digits).
void appendNumber(std::string& out, double v);

}  // namespace scorpius::protocol
