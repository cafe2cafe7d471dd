// Monitor messages and the scene graph: the input is a sparkmonitor.log excerpt, one payload a
// line, decoded in order so deltas meet the scene of an earlier full message. Whatever the
// bytes, a decode either succeeds or fails with one line, and a frame can be taken after each.

#include <cmath>
#include <cstdint>
#include <string_view>

#include "fuzz_check.h"
#include "protocol/monitor_decoder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view rest(reinterpret_cast<const char*>(data), size);
  scorpius::protocol::MonitorDecoder decoder;
  scorpius::Frame frame;
  std::uint64_t failed = 0;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    const std::string_view line = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
    if (auto s = decoder.decode(line); !s) {
      ++failed;
      scorpius::fuzz::checkOneLine(s.error().message);
    }
    decoder.frameInto(frame);
    if (decoder.hasScene()) {
      const auto& nodes = decoder.scene().nodes();
      for (const auto& n : nodes) {
        scorpius::fuzz::check(n.end <= nodes.size(), "a subtree ends past the node list");
      }
      (void)decoder.scene().topLevel();
    }
  }
  scorpius::fuzz::check(decoder.stats().failed == failed, "failed messages miscounted");
  return 0;
}
