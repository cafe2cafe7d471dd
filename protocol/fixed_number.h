#pragma once
// The perceptor text's numbers: printf("%.2f") without printf (perceptor text is the embedded
// server's hottest path), and the value that text reads back as, computed without the text
// (what an in-process agent gets when the server skips the text, wire_image.h).

#include <cstddef>

namespace scorpius::protocol {

inline constexpr std::size_t kFixedMax = 320;  // "%.2f" of the largest double is 313 characters

// Writes v as "%.2f" writes it at `at` (room for kFixedMax bytes) and returns the end. Values
// near a rounding tie, huge or non-finite go to snprintf, so the output is always identical.
char* writeFixed(char* at, double v);

// The value the percept readers give for writeFixed's text of v (its "%.2f" read back), bit
// for bit, including the sign of "-0.00". False when v is not finite: the readers refuse the
// text ("inf", "nan") and the message has to go as text for its error.
bool fixedImage(double v, double& image);

}  // namespace scorpius::protocol
