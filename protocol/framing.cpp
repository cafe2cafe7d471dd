#include "protocol/framing.h"

#include <limits>

#include "protocol/sexpr_reader.h"

namespace scorpius::protocol {

Status appendFrame(std::string& out, std::string_view payload) {
  if (payload.size() > std::numeric_limits<std::uint32_t>::max()) {
    return Error{"frame: payload of " + std::to_string(payload.size()) +
                 " bytes does not fit a 4-byte length prefix"};
  }
  const auto n = static_cast<std::uint32_t>(payload.size());
  out.push_back(static_cast<char>((n >> 24) & 0xff));
  out.push_back(static_cast<char>((n >> 16) & 0xff));
  out.push_back(static_cast<char>((n >> 8) & 0xff));
  out.push_back(static_cast<char>(n & 0xff));
  out.append(payload);
  return Ok{};
}

Result<std::string> encodeFrame(std::string_view payload) {
  std::string out;
  out.reserve(payload.size() + kFrameHeaderBytes);
  Status s = appendFrame(out, payload);
  if (!s) return s.error();
  return out;
}

std::uint32_t decodeFrameLength(const char* header) {
  const auto* b = reinterpret_cast<const unsigned char*>(header);
  return (std::uint32_t{b[0]} << 24) | (std::uint32_t{b[1]} << 16) | (std::uint32_t{b[2]} << 8) |
         std::uint32_t{b[3]};
}

FrameAssembler::FrameAssembler(std::size_t maxPayloadBytes, std::string source)
    : maxPayload_(maxPayloadBytes), source_(std::move(source)) {}

// Validates every header that has fully arrived, so a huge length is refused at once rather
// than after gigabytes of buffering.
Status FrameAssembler::checkHeader() {
  while (checkedPos_ + kFrameHeaderBytes <= buffer_.size()) {
    const std::uint32_t n = decodeFrameLength(buffer_.data() + checkedPos_);
    if (n > maxPayload_) {
      const std::uint64_t streamOffset = bytesFed_ - (buffer_.size() - checkedPos_);
      failed_ = true;
      failure_ = makeError(source_, streamOffset,
                           "message " + std::to_string(framesChecked_) + ": length prefix " +
                               std::to_string(n) + " exceeds the cap of " +
                               std::to_string(maxPayload_) + " bytes")
                     .message;
      return Error{failure_};
    }
    ++framesChecked_;
    checkedPos_ += kFrameHeaderBytes + n;
  }
  return Ok{};
}

Status FrameAssembler::feed(std::string_view bytes) {
  if (failed_) return Error{failure_};
  // Drop consumed bytes before growing, so memory stays near one frame.
  if (readPos_ > 0 && readPos_ >= buffer_.size() / 2) {
    buffer_.erase(0, readPos_);
    checkedPos_ -= readPos_;
    readPos_ = 0;
  }
  buffer_.append(bytes);
  bytesFed_ += bytes.size();
  return checkHeader();
}

bool FrameAssembler::pop(std::string& payload) {
  // Only headers already validated by checkHeader() are trusted.
  if (readPos_ >= checkedPos_) return false;
  const std::uint32_t n = decodeFrameLength(buffer_.data() + readPos_);
  if (buffer_.size() - readPos_ - kFrameHeaderBytes < n) return false;
  payload.assign(buffer_, readPos_ + kFrameHeaderBytes, n);
  readPos_ += kFrameHeaderBytes + n;
  ++framesPopped_;
  if (readPos_ == buffer_.size()) {
    buffer_.clear();
    checkedPos_ -= readPos_;
    readPos_ = 0;
  }
  return true;
}

void FrameAssembler::reset() {
  buffer_.clear();
  readPos_ = 0;
  checkedPos_ = 0;
  framesPopped_ = 0;
  framesChecked_ = 0;
  bytesFed_ = 0;
  failed_ = false;
  failure_.clear();
}

}  // namespace scorpius::protocol
