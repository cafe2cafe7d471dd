#include "monitor/trace_sender.h"

#include <arpa/inet.h>

#include "protocol/trace_codec.h"

namespace scorpius::cli {

Status checkUdpTarget(const Endpoint& to) {
  in_addr address{};
  if (::inet_pton(AF_INET, to.host.c_str(), &address) != 1) {
    return Error{to.str() + ": not an IPv4 address"};
  }
  if (to.port <= 0 || to.port > 65535) return Error{to.str() + ": port must be 1..65535"};
  return Ok{};
}

Result<TraceSender> TraceSender::open(const Endpoint& to) {
  auto socket = UdpSocket::bind("0.0.0.0", 0);
  if (!socket) return Error{"traces to " + to.str() + ": " + socket.error().message};
  // A bad target address fails here, once, rather than at every send.
  if (Status s = checkUdpTarget(to); !s) return Error{"traces to " + s.error().message};
  return TraceSender(std::move(socket).value(), to);
}

void TraceSender::send(const DecisionTrace& trace) {
  auto encoded = protocol::encodeTraceDatagram(trace);
  if (!encoded) {
    ++counters_.unencodable;
    if (firstError_.empty()) firstError_ = encoded.error().message;
    return;
  }
  if (Status s = socket_.sendTo(to_.host, to_.port, encoded->bytes); !s) {
    ++counters_.failed;
    if (firstError_.empty()) firstError_ = s.error().message;
    return;
  }
  ++counters_.datagrams;
  counters_.bytes += encoded->bytes.size();
  if (encoded->trimmed) ++counters_.trimmed;
}

}  // namespace scorpius::cli
