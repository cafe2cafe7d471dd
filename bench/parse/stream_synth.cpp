#include "stream_synth.h"

#include <cstdio>

#include "protocol/capture_reader.h"
#include "protocol/sexpr.h"
#include "protocol/sexpr_number.h"

namespace scorpius::bench {
namespace {

using protocol::SExprReader;
using Token = SExprReader::Token;

constexpr int kRobotsPerSide = 11;
constexpr std::size_t kFieldNodes = 36;  // top-level nodes of the empty field

// Byte spans of the top-level nodes of the node list (the third expression of a message).
struct Split {
  std::string head;                // predicates and "(RSG 0 1)(" up to the first node
  std::vector<std::string> nodes;  // each top-level "(nd ...)"
};

Result<Split> splitNodes(const std::string& payload) {
  auto tree = protocol::parseSExpr(payload);
  if (!tree) return tree.error();
  std::vector<std::size_t> starts;
  for (protocol::SExpr n : tree->root().child(2)) starts.push_back(n.offset());
  if (starts.empty()) return Error{"fixture message without nodes"};
  Split s;
  s.head = payload.substr(0, starts[0]);
  starts.push_back(payload.size() - 1);  // the node list's ')'
  for (std::size_t i = 0; i + 1 < starts.size(); ++i) {
    s.nodes.push_back(payload.substr(starts[i], starts[i + 1] - starts[i]));
  }
  return s;
}

// Copies a robot container, rewriting matNum<n>/matLeft|matRight and shifting the world
// translation (m[12], m[13]) of each body part TRF (depth 3: list, container, part).
std::string cloneRobot(const std::string& text, int unum, bool left, double dx, double dy) {
  std::string out;
  out.reserve(text.size() + 64);
  SExprReader r(text);
  std::size_t copied = 0;
  int sltIndex = -1;
  std::size_t sltDepth = 0;
  for (Token t = r.next(); t != Token::End && t != Token::Error; t = r.next()) {
    if (t == Token::Close && sltIndex >= 0 && r.depth() < sltDepth) sltIndex = -1;
    if (t != Token::Atom) continue;
    const std::string_view a = r.atom();
    std::string replacement;
    if (a == "SLT") {
      sltIndex = r.depth() == 3 ? 0 : -2;  // only body parts hold world poses
      sltDepth = r.depth();
      continue;
    }
    if (sltIndex >= 0) {
      if (sltIndex == 12 || sltIndex == 13) {
        const double v = *protocol::parseDouble(a) + (sltIndex == 12 ? dx : dy);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", v);
        replacement = buf;
      }
      ++sltIndex;
    } else if (a.starts_with("matNum") && a.size() > 6) {
      replacement = "matNum" + std::to_string(unum);
    } else if (a == "matLeft" || a == "matRight") {
      replacement = left ? "matLeft" : "matRight";
    }
    if (replacement.empty()) continue;
    out.append(text, copied, r.offset() - copied);
    out.append(replacement);
    copied = r.offset() + a.size();
  }
  out.append(text, copied, std::string::npos);
  return out;
}

// 22 robots from the 6 containers: robot k of a side copies container k % 3 of that side.
std::string widen(const Split& s) {
  std::string out = s.head;
  for (std::size_t i = 0; i < kFieldNodes; ++i) out += s.nodes[i];
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < kRobotsPerSide; ++k) {
      const std::string& source = s.nodes[kFieldNodes + static_cast<std::size_t>(side * 3 + k % 3)];
      const double dx = side == 0 ? -1.0 * (k / 3) : 1.0 * (k / 3);
      out += cloneRobot(source, k + 1, side == 0, dx, 1.5 * (k / 3));
    }
  }
  out += ")";
  return out;
}

}  // namespace

Result<SynthStream> makeTwentyTwoRobotStream(const std::string& fixtureDir, int cycles) {
  auto capture = protocol::readMonitorCapture(fixtureDir + "/rcssserver3d-monitor-sample.txt");
  if (!capture) return capture.error();
  std::vector<std::string> base;
  for (std::size_t i = 275; i < 300; ++i) {
    auto split = splitNodes(capture->messages.at(i).payload);
    if (!split) return split.error();
    if (split->nodes.size() != kFieldNodes + 6) return Error{"fixture message shape changed"};
    base.push_back(widen(*split));
  }
  SynthStream s;
  s.fullBytes = base[0].size();
  std::size_t deltaSum = 0;
  for (std::size_t i = 1; i < base.size(); ++i) deltaSum += base[i].size();
  s.deltaBytes = deltaSum / (base.size() - 1);
  for (int c = 0; c < cycles; ++c) {
    s.messages.push_back(base[0]);
    for (int d = 0; d < 15; ++d)
      s.messages.push_back(base[1 + static_cast<std::size_t>((c * 15 + d) % 24)]);
  }
  for (const auto& m : s.messages) s.bytes += m.size();
  return s;
}

}  // namespace scorpius::bench
