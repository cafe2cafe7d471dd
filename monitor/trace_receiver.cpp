#include "monitor/trace_receiver.h"

#include <algorithm>

#include "protocol/trace_codec.h"

namespace scorpius::cli {

Result<TraceReceiver> TraceReceiver::open(const UdpReceiverOptions& options) {
  auto socket = UdpSocket::bind(options.host, options.port);
  if (!socket) return Error{"trace receiver: " + socket.error().message};
  return TraceReceiver(std::move(*socket), options);
}

Result<std::vector<DecisionTrace>> TraceReceiver::poll() {
  loggedThisPoll_ = 0;
  std::vector<DecisionTrace> out;
  std::vector<std::uint8_t> buffer(1 << 16);
  for (std::size_t handled = 0; handled < options_.maxDatagramsPerPoll; ++handled) {
    auto n = socket_.receive(buffer);
    if (!n) return n.error();
    if (*n < 0) break;
    const auto size = std::min<std::size_t>(static_cast<std::size_t>(*n), buffer.size());
    feed(std::span<const std::uint8_t>(buffer.data(), size), out);
  }
  return out;
}

void TraceReceiver::feed(std::span<const std::uint8_t> datagram, std::vector<DecisionTrace>& out) {
  ++counters_.datagrams;
  auto trace = protocol::decodeTrace(datagram, "trace-udp");
  if (!trace) {
    ++counters_.dropped;
    if (loggedThisPoll_ < options_.maxLogLinesPerPoll) {
      ++loggedThisPoll_;
      log_.push_back(trace.error().message);
    } else {
      ++counters_.suppressedLogLines;
    }
    return;
  }
  ++counters_.decoded;
  if (datagram.size() > 3 && (datagram[3] & 1) != 0) ++counters_.trimmed;
  out.push_back(std::move(*trace));
}

std::vector<std::string> TraceReceiver::takeLog() {
  loggedThisPoll_ = 0;
  return std::exchange(log_, {});
}

void TraceTimeline::add(DecisionTrace trace) {
  auto& list = byPlayer_[static_cast<int>(trace.player.side) * 256 + trace.player.unum];
  const auto at = std::upper_bound(list.begin(), list.end(), trace.time_s,
                                   [](double t, const DecisionTrace& d) { return t < d.time_s; });
  list.insert(at, std::move(trace));
}

std::vector<DecisionTrace> TraceTimeline::at(double time_s) const {
  std::vector<DecisionTrace> out;
  for (const DecisionTrace* t : latestAt(time_s)) out.push_back(*t);
  return out;
}

std::vector<const DecisionTrace*> TraceTimeline::latestAt(double time_s) const {
  std::vector<const DecisionTrace*> out;
  for (const auto& [key, list] : byPlayer_) {
    const auto after =
        std::upper_bound(list.begin(), list.end(), time_s,
                         [](double t, const DecisionTrace& d) { return t < d.time_s; });
    if (after == list.begin()) continue;
    const DecisionTrace& latest = *(after - 1);
    if (time_s - latest.time_s <= maxAge_s_) out.push_back(&latest);
  }
  return out;
}

void TraceTimeline::forgetBefore(double time_s) {
  for (auto& [key, list] : byPlayer_) {
    const auto keep =
        std::lower_bound(list.begin(), list.end(), time_s,
                         [](const DecisionTrace& d, double t) { return d.time_s < t; });
    list.erase(list.begin(), keep);
  }
}

std::size_t TraceTimeline::size() const {
  std::size_t n = 0;
  for (const auto& [key, list] : byPlayer_) n += list.size();
  return n;
}

}  // namespace scorpius::cli
