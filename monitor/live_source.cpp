#include "monitor/live_source.h"

#include <algorithm>
#include <thread>

namespace scorpius::cli {
namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

constexpr milliseconds kFirstBackoff{100};
constexpr milliseconds kMaxBackoff{2000};
constexpr milliseconds kPollSlice{100};  // how long one wait may block before checking stop

}  // namespace

LiveServerSource::LiveServerSource(LiveOptions options, std::function<bool()> stopRequested)
    : options_(std::move(options)),
      stopRequested_(std::move(stopRequested)),
      assembler_(options_.maxMessageBytes, options_.endpoint.str()),
      buffer_(std::size_t{1} << 16) {}

std::string LiveServerSource::where() const {
  return options_.endpoint.str() + " message " + std::to_string(received_);
}

Status LiveServerSource::sendCommand(std::string_view command) {
  auto framed = protocol::encodeFrame(command);
  if (!framed) return framed.error();
  return connection_.sendAll(*framed);
}

SourceItem LiveServerSource::connectWithBackoff() {
  const auto giveUpAt = Clock::now() + options_.reconnectFor;
  milliseconds backoff = kFirstBackoff;
  std::string lastError;
  while (!stopRequested_()) {
    auto conn = TcpConnection::connect(options_.endpoint, options_.connectTimeout);
    if (conn) {
      connection_ = std::move(conn).value();
      assembler_.reset();
      sceneBroken_ = connects_++ > 0;
      lastByte_ = Clock::now();
      if (!commandsSent_) {
        commandsSent_ = true;
        for (const std::string& c : options_.commands) {
          if (Status s = sendCommand(c); !s)
            return {SourceItem::Kind::Warning, {}, s.error().message, true};
        }
      }
      return {SourceItem::Kind::Warning, {}, {}, false};  // connected; caller loops on
    }
    lastError = conn.error().message;
    if (Clock::now() + backoff > giveUpAt) break;
    std::this_thread::sleep_for(backoff);
    backoff = std::min(backoff * 2, kMaxBackoff);
  }
  if (stopRequested_()) return {SourceItem::Kind::End, {}, {}, false};
  return {SourceItem::Kind::End,
          {},
          lastError + " (gave up reconnecting after " +
              std::to_string(options_.reconnectFor.count() / 1000) + " s)",
          false};
}

SourceItem LiveServerSource::receiveMore() {
  const auto got = connection_.receive(buffer_.data(), buffer_.size(), kPollSlice);
  if (!got) {
    const std::size_t lost = assembler_.pendingBytes();
    std::string why = got.error().message;
    if (lost > 0) why += " mid-message (" + std::to_string(lost) + " bytes dropped)";
    return {SourceItem::Kind::Warning, {}, why + "; reconnecting", true};
  }
  if (*got == 0) {
    if (Clock::now() - lastByte_ > options_.silenceTimeout) {
      connection_ = TcpConnection();
      return {SourceItem::Kind::Warning,
              {},
              options_.endpoint.str() + ": no data for " +
                  std::to_string(options_.silenceTimeout.count()) + " ms; reconnecting",
              true};
    }
    return {SourceItem::Kind::Warning, {}, {}, false};
  }
  lastByte_ = Clock::now();
  if (Status s = assembler_.feed({buffer_.data(), *got}); !s) {
    connection_ = TcpConnection();  // no resync inside a stream with a bad length
    return {SourceItem::Kind::Warning, {}, s.error().message + "; reconnecting", true};
  }
  return {SourceItem::Kind::Warning, {}, {}, false};
}

SourceItem LiveServerSource::next() {
  while (!stopRequested_()) {
    if (assembler_.pop(payload_)) {
      ++received_;
      const bool broken = std::exchange(sceneBroken_, false);
      return {SourceItem::Kind::Payload, payload_, {}, broken};
    }
    SourceItem step = connection_.isOpen() ? receiveMore() : connectWithBackoff();
    if (step.kind == SourceItem::Kind::End) return step;
    if (step.sceneBroken) sceneBroken_ = true;
    if (!step.message.empty()) return step;  // a warning worth printing
  }
  return {SourceItem::Kind::End, {}, {}, false};
}

}  // namespace scorpius::cli
