#include "agent/world/say_codec.h"

#include <algorithm>
#include <cmath>

namespace scorpius::agent {
namespace {

// 64 digits the server lets through: printable, no space, no parentheses.
constexpr std::string_view kDigits =
    "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz+-";
constexpr int kTwoDigits = 64 * 64;
constexpr double kPosRange_m = 16.0;
constexpr double kVelRange_mps = 20.0;
constexpr int kMaxOpponents = 3;

int digitValue(char c) {
  const auto at = kDigits.find(c);
  return at == std::string_view::npos ? -1 : static_cast<int>(at);
}

void putDigits(std::string& out, int value, int count) {
  for (int i = count - 1; i >= 0; --i) {
    out.push_back(kDigits[static_cast<std::size_t>((value >> (6 * i)) & 63)]);
  }
}

// Two digits for a value in [-range, range), rounded to the nearest step and clamped.
void putScaled(std::string& out, double v, double range) {
  const double step = 2.0 * range / kTwoDigits;
  const long q = std::lround((v + range) / step);
  putDigits(out, static_cast<int>(std::clamp<long>(q, 0, kTwoDigits - 1)), 2);
}

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}
  std::optional<int> digits(int count) {
    if (pos_ + static_cast<std::size_t>(count) > text_.size()) return std::nullopt;
    int v = 0;
    for (int i = 0; i < count; ++i) {
      const int d = digitValue(text_[pos_++]);
      if (d < 0) return std::nullopt;
      v = v * 64 + d;
    }
    return v;
  }
  std::optional<double> scaled(double range) {
    const auto q = digits(2);
    if (!q) return std::nullopt;
    return *q * (2.0 * range / kTwoDigits) - range;
  }
  std::optional<Eigen::Vector2d> vec(double range) {
    const auto x = scaled(range);
    const auto y = scaled(range);
    if (!x || !y) return std::nullopt;
    return Eigen::Vector2d(*x, *y);
  }
  [[nodiscard]] bool atEnd() const { return pos_ == text_.size(); }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

bool readBallBody(Reader& r, SayMessage& m) {
  const auto ball = r.vec(kPosRange_m);
  const auto vel = r.vec(kVelRange_mps);
  const auto self = r.vec(kPosRange_m);
  const auto mark = r.digits(1);
  if (!ball || !vel || !self || !mark || *mark > 11) return false;
  m.ballPos_m = *ball;
  m.ballVel_mps = *vel;
  m.senderPos_m = *self;
  m.marking = *mark;
  return r.atEnd();
}

bool readOpponents(Reader& r, SayMessage& m) {
  while (!r.atEnd() && m.opponents.size() < kMaxOpponents) {
    const auto unum = r.digits(1);
    const auto pos = r.vec(kPosRange_m);
    if (!unum || !pos || *unum < 1 || *unum > 11) return false;
    m.opponents.push_back({*unum, *pos});
  }
  return r.atEnd();
}

}  // namespace

std::string encodeSay(const SayMessage& m) {
  std::string out;
  out.reserve(kMaxSayLength);
  out.push_back(static_cast<char>(m.kind));
  putDigits(out, std::clamp(m.sender, 0, 63), 1);
  const long cycle = std::lround(m.observed_s / kCycle_s);
  putDigits(out, static_cast<int>(((cycle % kTwoDigits) + kTwoDigits) % kTwoDigits), 2);
  if (m.kind == SayMessage::Kind::Ball) {
    putScaled(out, m.ballPos_m.x(), kPosRange_m);
    putScaled(out, m.ballPos_m.y(), kPosRange_m);
    putScaled(out, m.ballVel_mps.x(), kVelRange_mps);
    putScaled(out, m.ballVel_mps.y(), kVelRange_mps);
    putScaled(out, m.senderPos_m.x(), kPosRange_m);
    putScaled(out, m.senderPos_m.y(), kPosRange_m);
    putDigits(out, std::clamp(m.marking, 0, 11), 1);
    return out;
  }
  const auto n = std::min<std::size_t>(m.opponents.size(), kMaxOpponents);
  for (std::size_t i = 0; i < n; ++i) {
    putDigits(out, std::clamp(m.opponents[i].unum, 1, 11), 1);
    putScaled(out, m.opponents[i].pos_m.x(), kPosRange_m);
    putScaled(out, m.opponents[i].pos_m.y(), kPosRange_m);
  }
  return out;
}

std::optional<SayMessage> decodeSay(std::string_view text, double heard_s) {
  if (text.size() < 4 || text.size() > kMaxSayLength) return std::nullopt;
  SayMessage m;
  if (text[0] != 'B' && text[0] != 'O') return std::nullopt;
  m.kind = static_cast<SayMessage::Kind>(text[0]);
  Reader r(text.substr(1));
  const auto sender = r.digits(1);
  const auto cycleMod = r.digits(2);
  if (!sender || !cycleMod || *sender < 1 || *sender > 11) return std::nullopt;
  m.sender = *sender;
  // The observation is at most 4096 cycles (82 s) older than the hearing: unwrap backwards.
  const long heardCycle = std::lround(heard_s / kCycle_s);
  const long back = ((heardCycle - *cycleMod) % kTwoDigits + kTwoDigits) % kTwoDigits;
  m.observed_s = static_cast<double>(heardCycle - back) * kCycle_s;
  const bool ok = m.kind == SayMessage::Kind::Ball ? readBallBody(r, m) : readOpponents(r, m);
  if (!ok) return std::nullopt;
  return m;
}

}  // namespace scorpius::agent
