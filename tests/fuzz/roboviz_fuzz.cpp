// RoboViz drawing datagrams from any sender on the LAN: decoding executes what parsed and drops
// the rest with one reason; the parsed commands are applied to the drawing sets and re-encoded.

#include <cstdint>
#include <span>

#include "fuzz_check.h"
#include "protocol/roboviz_scene.h"
#include "protocol/roboviz_wire.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto decoded = scorpius::protocol::decodeRoboVizDatagram(std::span(data, size), "fuzz");
  if (decoded.error) {
    scorpius::fuzz::checkOneLine(decoded.error->message);
    scorpius::fuzz::check(decoded.error->offset <= size, "an error offset past the datagram");
  }
  scorpius::protocol::RoboVizSets sets;
  sets.apply(decoded.commands);
  (void)sets.visible();
  // Everything that decoded can be sent again: our encoder accepts what our decoder produces.
  for (const auto& command : decoded.commands) {
    auto bytes = scorpius::protocol::encodeRoboVizCommand(command);
    scorpius::fuzz::check(static_cast<bool>(bytes), "a decoded command does not encode");
    const auto back = scorpius::protocol::decodeRoboVizDatagram(*bytes, "fuzz re-encoded");
    scorpius::fuzz::check(!back.error && back.commands.size() == 1,
                          "a re-encoded command does not decode");
  }
  return 0;
}
