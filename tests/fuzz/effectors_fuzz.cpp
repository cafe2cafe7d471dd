// Effector messages as the embedded server reads them from agents it does not control: any
// bytes parse or fail with one line; a parsed message written back parses to the same commands.

#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "protocol/agent_effectors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto commands = scorpius::protocol::parseEffectors(text, "fuzz");
  if (!commands) {
    scorpius::fuzz::checkOneLine(commands.error().message);
    return 0;
  }
  const std::string written = scorpius::protocol::writeEffectors(*commands);
  auto again = scorpius::protocol::parseEffectors(written, "fuzz rewritten");
  scorpius::fuzz::check(static_cast<bool>(again), "written effectors do not parse");
  scorpius::fuzz::check(again->size() == commands->size(), "rewritten effectors lost commands");
  scorpius::fuzz::check(scorpius::protocol::writeEffectors(*again) == written,
                        "writing parsed effectors is not stable");
  return 0;
}
