#pragma once
// Non-blocking UDP receivers for the monitor: RoboViz drawings (port 32769, exactly as RoboViz
// listens, roboviz-drawing-protocol.md section 7) here, decision traces in trace_receiver.h.
// poll() style: no threads; the render loop calls poll() once per frame, then snapshot().

#include <algorithm>
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "monitor/send_budget.h"
#include "overlays/roboviz_scene.h"
#include "protocol/roboviz_scene.h"
#include "soccer/result.h"

namespace scorpius::cli {

// A bound, non-blocking UDP socket (shared by both receivers). Move-only.
class UdpSocket {
 public:
  UdpSocket() = default;
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;
  ~UdpSocket();

  // Port 0 picks a free port (tests); the receive buffer is raised to at least 64 KiB.
  static Result<UdpSocket> bind(const std::string& host, int port);
  // One datagram into `buffer` (its size, possibly 0), or -1 when none is waiting.
  Result<long> receive(std::span<std::uint8_t> buffer);
  // For tests and senders: one datagram from this socket to host:port.
  Status sendTo(const std::string& host, int port, std::span<const std::uint8_t> bytes);
  [[nodiscard]] int port() const { return port_; }

 private:
  int fd_ = -1;
  int port_ = 0;
};

// 22 agents drawing every 0.02 s cycle in 4 datagrams each send 4,400 datagrams a second.
inline constexpr double kDefaultMaxDatagramsPerSecond = 10000;

struct UdpReceiverOptions {
  std::string host = "127.0.0.1";  // loopback by default: debug drawings are not for the LAN
  int port = protocol::kRoboVizPort;
  std::size_t maxDatagramsPerPoll = 512;  // read per poll; the rest wait in the kernel buffer
  std::size_t maxLogLinesPerPoll = 4;     // rate limit of the error log; the rest are counted
  // RoboViz receiver: datagrams read beyond this sustained rate (with a burst of one second's
  // worth) are discarded unparsed and counted; 0 = no limit.
  double maxDatagramsPerSecond = kDefaultMaxDatagramsPerSecond;
};

// One datagram at a time through the sender's token bucket (send_budget.h), with a burst of one
// second's worth but at least one datagram, so rates below 1/s work.
class DatagramRateLimit {
 public:
  explicit DatagramRateLimit(double perSecond) : budget_(perSecond, std::max(1.0, perSecond)) {}
  // True when one more datagram fits the rate at time now_s.
  bool admit(double now_s) { return budget_.admit(1, now_s); }

 private:
  SendBudget budget_;
};

struct RoboVizCounters {
  std::uint64_t datagrams = 0;
  std::uint64_t commands = 0;          // commands executed
  std::uint64_t droppedDatagrams = 0;  // datagrams whose tail was dropped by a parse error
  std::uint64_t oversize = 0;          // datagrams over 512 bytes: accepted, but RoboViz truncates
  std::uint64_t suppressedLogLines = 0;
  std::uint64_t overRate = 0;  // discarded unparsed: over maxDatagramsPerSecond
  std::array<std::uint64_t, protocol::kRvDropReasonCount> byReason{};
};

class RoboVizReceiver {
 public:
  static Result<RoboVizReceiver> open(const UdpReceiverOptions& options = {});
  // Handles every waiting datagram up to the per-poll limit; returns how many it handled
  // (parsed, not those discarded over the rate). now_s: seconds on a monotonic clock; poll()
  // without it reads std::chrono::steady_clock.
  Result<std::size_t> poll(double now_s);
  Result<std::size_t> poll();
  // One datagram through the same path without a socket (RoboViz log playback, tests).
  void feed(std::span<const std::uint8_t> datagram);
  // The drawings visible now, copied, for one frame (receiver rule 5).
  [[nodiscard]] overlays::RoboVizScene snapshot() const;
  [[nodiscard]] const protocol::RoboVizSets& sets() const { return sets_; }
  [[nodiscard]] const RoboVizCounters& counters() const { return counters_; }
  // Log lines since the last call ("roboviz:17: bad F6 float ... | 01 00 2d ..."), rate-limited.
  std::vector<std::string> takeLog();
  [[nodiscard]] int port() const { return socket_.port(); }

 private:
  RoboVizReceiver(UdpSocket socket, UdpReceiverOptions options)
      : socket_(std::move(socket)),
        options_(std::move(options)),
        rate_(options_.maxDatagramsPerSecond) {}
  void log(std::string line);

  UdpSocket socket_;
  UdpReceiverOptions options_;
  DatagramRateLimit rate_;
  protocol::RoboVizSets sets_;
  RoboVizCounters counters_;
  std::vector<std::string> log_;
  std::size_t loggedThisPoll_ = 0;
};

// The protocol-side visible state as the overlays' plain data.
overlays::RoboVizScene toOverlayScene(const protocol::RvVisible& visible);

}  // namespace scorpius::cli
