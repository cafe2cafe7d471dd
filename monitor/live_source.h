#pragma once
// Payloads from a running rcssserver3d (or `scorpius serve`) as a monitor client on TCP 3200.
// The server going away is expected: the source reconnects with exponential backoff, tells the
// receiver that its scene is broken (the server sends a full state on connect), and gives up
// only after `reconnectFor` without a connection.

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "monitor/payload_source.h"
#include "monitor/tcp_connection.h"
#include "protocol/framing.h"

namespace scorpius::cli {

struct LiveOptions {
  Endpoint endpoint;
  std::chrono::milliseconds connectTimeout{2000};
  std::chrono::milliseconds silenceTimeout{10000};  // no byte for this long: reconnect
  std::chrono::milliseconds reconnectFor{30000};    // give up after this long disconnected
  std::size_t maxMessageBytes = protocol::kDefaultMaxFrameBytes;
  std::vector<std::string> commands;  // monitor commands sent once, after the first connect
};

class LiveServerSource final : public PayloadSource {
 public:
  LiveServerSource(LiveOptions options, std::function<bool()> stopRequested);
  SourceItem next() override;
  [[nodiscard]] std::string where() const override;
  [[nodiscard]] int connects() const { return connects_; }
  // Sends one monitor command now, framed (e.g. "(reqfullstate)").
  Status sendCommand(std::string_view command);

 private:
  SourceItem connectWithBackoff();
  SourceItem receiveMore();

  LiveOptions options_;
  std::function<bool()> stopRequested_;
  TcpConnection connection_;
  protocol::FrameAssembler assembler_;
  std::string payload_;
  std::vector<char> buffer_;
  std::uint64_t received_ = 0;
  int connects_ = 0;
  bool sceneBroken_ = false;
  bool commandsSent_ = false;
  std::chrono::steady_clock::time_point lastByte_;
};

}  // namespace scorpius::cli
