#pragma once
// Where monitor payloads come from: a recorded log, a fixture capture, a live server or the
// embedded match. Every source hands out the same bytes the real server's monitor port carries,
// so one decoder (protocol/) serves them all (DESIGN.md section 1).

#include <string>
#include <string_view>

namespace scorpius::cli {

struct SourceItem {
  enum class Kind {
    Payload,  // `payload` holds one monitor message, valid until the next call
    Warning,  // something was skipped (`message` says what and where); call next() again
    End,      // no more payloads; `message` is empty for a clean end, else the fatal reason
  };
  Kind kind = Kind::End;
  std::string_view payload;
  std::string message;
  // True when the receiver must forget its scene and wait for a full state (reconnect, a
  // skipped log line): deltas after it do not continue the old scene.
  bool sceneBroken = false;
};

class PayloadSource {
 public:
  virtual ~PayloadSource() = default;
  virtual SourceItem next() = 0;
  // Where the current payload came from, for messages: "match.log:42", "127.0.0.1:3200 #17".
  [[nodiscard]] virtual std::string where() const = 0;
};

}  // namespace scorpius::cli
