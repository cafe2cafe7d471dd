// Agent perceptor messages (what our agent reads from the server): any bytes parse or fail
// with one line; what parses is written back and parses again to the same message.

#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "protocol/agent_perceptors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto percept = scorpius::protocol::parsePercept(text, "fuzz");
  if (!percept) {
    scorpius::fuzz::checkOneLine(percept.error().message);
    return 0;
  }
  const std::string written = scorpius::protocol::writePercept(*percept);
  auto again = scorpius::protocol::parsePercept(written, "fuzz rewritten");
  scorpius::fuzz::check(static_cast<bool>(again), "a written percept does not parse");
  // The writer rounds numbers to "%.2f", so a second write is the fixed point.
  scorpius::fuzz::check(scorpius::protocol::writePercept(*again) == written,
                        "writing a parsed percept is not stable");
  return 0;
}
