// Decision traces: one UDP datagram per agent per cycle, or a trace file. Any bytes decode or
// fail with one line; a decoded trace encodes, and decoding that encoding is a fixed point.

#include <cstdint>
#include <span>

#include "fuzz_check.h"
#include "protocol/trace_codec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> bytes(data, size);
  auto trace = scorpius::protocol::decodeTrace(bytes, "fuzz");
  if (trace) {
    auto encoded = scorpius::protocol::encodeTrace(*trace);
    scorpius::fuzz::check(static_cast<bool>(encoded), "a decoded trace does not encode");
    auto again = scorpius::protocol::decodeTrace(*encoded, "fuzz re-encoded");
    scorpius::fuzz::check(static_cast<bool>(again), "a re-encoded trace does not decode");
    auto twice = scorpius::protocol::encodeTrace(*again);
    scorpius::fuzz::check(twice && *twice == *encoded, "trace encoding is not stable");
  } else {
    scorpius::fuzz::checkOneLine(trace.error().message);
  }
  auto file = scorpius::protocol::decodeTraceFile(bytes, "fuzz file");
  if (!file) scorpius::fuzz::checkOneLine(file.error().message);
  return 0;
}
