#include "monitor/roboviz_receiver.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <utility>

namespace scorpius::cli {
namespace {

constexpr int kReceiveBufferBytes = 1 << 16;  // receiver rule 1: at least 64 KiB

Result<sockaddr_in> address(const std::string& host, int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  if (port < 0 || port > 65535 || inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) {
    return Error{"udp: bad address " + host + ":" + std::to_string(port) +
                 " (an IPv4 address and a port 0..65535)"};
  }
  return a;
}

std::string hexDump(std::span<const std::uint8_t> bytes, std::size_t max = 48) {
  std::string out;
  char b[4];
  for (std::size_t i = 0; i < bytes.size() && i < max; ++i) {
    std::snprintf(b, sizeof b, "%02x ", bytes[i]);
    out += b;
  }
  if (bytes.size() > max) out += "...";
  return out;
}

}  // namespace

UdpSocket::UdpSocket(UdpSocket&& other) noexcept : fd_(other.fd_), port_(other.port_) {
  other.fd_ = -1;
}
UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    port_ = other.port_;
    other.fd_ = -1;
  }
  return *this;
}
UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

Result<UdpSocket> UdpSocket::bind(const std::string& host, int port) {
  auto addr = address(host, port);
  if (!addr) return addr.error();
  UdpSocket s;
  s.fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (s.fd_ < 0) return Error{"udp: socket(): " + std::string(std::strerror(errno))};
  const int size = kReceiveBufferBytes;
  ::setsockopt(s.fd_, SOL_SOCKET, SO_RCVBUF, &size, sizeof size);
  if (::bind(s.fd_, reinterpret_cast<const sockaddr*>(&*addr), sizeof *addr) != 0) {
    return Error{"udp: cannot bind " + host + ":" + std::to_string(port) + ": " +
                 std::strerror(errno)};
  }
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  ::getsockname(s.fd_, reinterpret_cast<sockaddr*>(&bound), &length);
  s.port_ = ntohs(bound.sin_port);
  return s;
}

Result<long> UdpSocket::receive(std::span<std::uint8_t> buffer) {
  const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), MSG_TRUNC);
  if (n >= 0) return static_cast<long>(n);
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return -1L;
  return Error{"udp: recv on port " + std::to_string(port_) + ": " + std::strerror(errno)};
}

Status UdpSocket::sendTo(const std::string& host, int port, std::span<const std::uint8_t> bytes) {
  auto addr = address(host, port);
  if (!addr) return addr.error();
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0,
                             reinterpret_cast<const sockaddr*>(&*addr), sizeof *addr);
  if (n != static_cast<ssize_t>(bytes.size())) {
    return Error{"udp: sendto " + host + ":" + std::to_string(port) + ": " + std::strerror(errno)};
  }
  return Ok{};
}

Result<RoboVizReceiver> RoboVizReceiver::open(const UdpReceiverOptions& options) {
  auto socket = UdpSocket::bind(options.host, options.port);
  if (!socket) return Error{"roboviz receiver: " + socket.error().message};
  return RoboVizReceiver(std::move(*socket), options);
}

Result<std::size_t> RoboVizReceiver::poll() {
  const auto now = std::chrono::steady_clock::now().time_since_epoch();
  return poll(std::chrono::duration<double>(now).count());
}

Result<std::size_t> RoboVizReceiver::poll(double now_s) {
  loggedThisPoll_ = 0;
  std::vector<std::uint8_t> buffer(1 << 16);
  std::size_t handled = 0;
  std::size_t overRate = 0;
  // Discarded datagrams are read too, so a flood cannot keep stale drawings queued.
  while (handled + overRate < options_.maxDatagramsPerPoll) {
    auto n = socket_.receive(buffer);
    if (!n) return n.error();
    if (*n < 0) break;
    if (!rate_.admit(now_s)) {
      ++overRate;
      continue;
    }
    const auto size = std::min<std::size_t>(static_cast<std::size_t>(*n), buffer.size());
    feed(std::span<const std::uint8_t>(buffer.data(), size));
    ++handled;
  }
  if (overRate > 0) {
    counters_.overRate += overRate;
    log("roboviz: dropped " + std::to_string(overRate) + " datagrams over the rate limit of " +
        std::to_string(static_cast<long long>(options_.maxDatagramsPerSecond)) +
        "/s (--roboviz-rate); " + std::to_string(counters_.overRate) + " in all");
  }
  return handled;
}

void RoboVizReceiver::feed(std::span<const std::uint8_t> datagram) {
  ++counters_.datagrams;
  if (datagram.size() > protocol::kRoboVizDatagramLimit) {
    ++counters_.oversize;
    log("roboviz: datagram of " + std::to_string(datagram.size()) +
        " bytes accepted; stock RoboViz would truncate it at 512");
  }
  const auto decoded = protocol::decodeRoboVizDatagram(datagram, "roboviz");
  // RoboViz executes each command as it parses, so what came before an error still counts.
  sets_.apply(decoded.commands);
  counters_.commands += decoded.commands.size();
  if (decoded.error) {
    ++counters_.droppedDatagrams;
    ++counters_.byReason[static_cast<std::size_t>(decoded.error->reason)];
    log(decoded.error->message + " | " + hexDump(datagram));
  }
}

void RoboVizReceiver::log(std::string line) {
  if (loggedThisPoll_ >= options_.maxLogLinesPerPoll) {
    ++counters_.suppressedLogLines;
    return;
  }
  ++loggedThisPoll_;
  log_.push_back(std::move(line));
}

std::vector<std::string> RoboVizReceiver::takeLog() {
  loggedThisPoll_ = 0;
  return std::exchange(log_, {});
}

overlays::RoboVizScene RoboVizReceiver::snapshot() const {
  return toOverlayScene(sets_.visible());
}

// The two shape enums list the same kinds in the same order (the wire's sub-types).
static_assert(static_cast<int>(overlays::RoboVizShapeKind::Annotation) ==
              static_cast<int>(protocol::RvShapeKind::Annotation));

overlays::RoboVizScene toOverlayScene(const protocol::RvVisible& visible) {
  overlays::RoboVizScene scene;
  scene.shapes.reserve(visible.shapes.size());
  for (const protocol::RvShape& s : visible.shapes) {
    scene.shapes.push_back({static_cast<overlays::RoboVizShapeKind>(s.kind), s.points, s.size,
                            s.thickness, s.rgba, s.text, s.set});
  }
  for (const protocol::RvAgentAnnotation& a : visible.agentAnnotations) {
    scene.agentTexts.push_back({a.agent, a.rgb, a.text});
  }
  return scene;
}

}  // namespace scorpius::cli
