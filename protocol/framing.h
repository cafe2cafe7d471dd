#pragma once
// SimSpark framing on both TCP ports: a 4-byte big-endian payload length, then the payload, no
// terminator (simspark-protocols.md section 1). FrameAssembler turns a byte stream that arrives
// in arbitrary pieces into whole payloads and refuses absurd lengths before buffering them.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "soccer/result.h"

namespace scorpius::protocol {

inline constexpr std::size_t kFrameHeaderBytes = 4;
inline constexpr std::size_t kDefaultMaxFrameBytes = std::size_t{64} << 20;  // 64 MiB

// Appends the length prefix and the payload to out. Payloads over 4 GiB cannot be framed.
Status appendFrame(std::string& out, std::string_view payload);
Result<std::string> encodeFrame(std::string_view payload);
// Reads a big-endian length from 4 bytes.
std::uint32_t decodeFrameLength(const char* header);

class FrameAssembler {
 public:
  explicit FrameAssembler(std::size_t maxPayloadBytes = kDefaultMaxFrameBytes,
                          std::string source = "stream");

  // Buffers bytes. Fails once a length prefix exceeds the cap; the stream cannot be resynced
  // after that (there are no markers), so the caller reconnects and calls reset().
  Status feed(std::string_view bytes);
  // Moves the next whole payload into `payload`; false when none is complete yet.
  bool pop(std::string& payload);

  // Bytes of an incomplete frame held back: non-zero when a stream ends mid-message.
  [[nodiscard]] std::size_t pendingBytes() const { return buffer_.size() - readPos_; }
  [[nodiscard]] std::uint64_t framesPopped() const { return framesPopped_; }
  [[nodiscard]] std::uint64_t bytesFed() const { return bytesFed_; }
  void reset();

 private:
  Status checkHeader();

  std::string buffer_;
  std::size_t readPos_ = 0;
  std::size_t maxPayload_;
  std::string source_;
  std::uint64_t framesPopped_ = 0;
  std::uint64_t bytesFed_ = 0;
  std::uint64_t framesChecked_ = 0;  // frames whose header has been validated
  std::size_t checkedPos_ = 0;       // buffer offset of the next header to validate
  bool failed_ = false;
  std::string failure_;
};

}  // namespace scorpius::protocol
