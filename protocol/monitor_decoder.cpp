#include "protocol/monitor_decoder.h"

#include <charconv>

namespace scorpius::protocol {
namespace {

using Token = SExprReader::Token;

}  // namespace

Status MonitorDecoder::decodeHeader(SExprReader& r, MonitorMessageKind& kind) {
  if (r.next() != Token::Open || r.next() != Token::Atom) {
    if (r.problem().empty()) r.fail("expected '(RSG 0 1)' or '(RDS 0 1)' after the predicates");
    return r.error(source_);
  }
  if (r.atom() == "RSG") {
    kind = MonitorMessageKind::Full;
  } else if (r.atom() == "RDS") {
    kind = MonitorMessageKind::Delta;
  } else {
    r.fail("expected RSG or RDS, found '" + std::string(r.atom()) + "'");
    return r.error(source_);
  }
  // The two version numbers are "0 1" in every capture; we do not depend on them.
  for (Token t = r.next(); t != Token::Close; t = r.next()) {
    if (t != Token::Atom) {
      if (r.problem().empty()) r.fail("expected version numbers in the RSG/RDS header");
      return r.error(source_);
    }
  }
  return Ok{};
}

// Classifying the objects is done once per full scene anyway (frameInto reuses it).
Status MonitorDecoder::checkRobots(std::size_t offset) {
  const std::size_t robots = objects_.bodyCount(scene_);
  if (robots <= limits_.maxRobots) return Ok{};
  scene_.clear();
  return makeError(source_, offset,
                   "scene has " + std::to_string(robots) + " robots, more than the limit of " +
                       std::to_string(limits_.maxRobots));
}

Status MonitorDecoder::decode(std::string_view payload) {
  lastIndex_ = nextIndex_++;
  ++stats_.messages;
  source_.assign("monitor message ");
  char digits[24];
  source_.append(digits, std::to_chars(digits, digits + sizeof digits, lastIndex_).ptr);

  SExprReader r(payload, limits_.maxDepth);
  Status s = readPredicates(r, source_, lastIndex_, state_);
  MonitorMessageKind kind = MonitorMessageKind::None;
  if (s) s = decodeHeader(r, kind);
  if (s) {
    const std::size_t sceneAt = r.offset() + 1;
    s = kind == MonitorMessageKind::Full ? scene_.readFull(r, source_)
                                         : scene_.applyDelta(r, source_);
    if (s && kind == MonitorMessageKind::Full) s = checkRobots(sceneAt);
  }
  if (s && r.next() != Token::End) {
    if (r.problem().empty()) r.fail("expected the end of the message after the node list");
    s = r.error(source_);
  }
  if (!s) {
    ++stats_.failed;
    lastKind_ = MonitorMessageKind::None;
    return s;
  }
  lastKind_ = kind;
  ++(kind == MonitorMessageKind::Full ? stats_.fullScenes : stats_.deltas);
  return Ok{};
}

void MonitorDecoder::frameInto(Frame& out) const {
  out.index = lastIndex_;
  out.game = state_.game;
  out.field = state_.field;
  if (scene_.valid()) {
    objects_.extract(scene_, out);
  } else {
    out.ball = BallState{};
    out.players.clear();
  }
}

Frame MonitorDecoder::frame() const {
  Frame f;
  frameInto(f);
  return f;
}

void MonitorDecoder::reset() {
  state_ = MonitorState{};
  scene_.clear();
  lastKind_ = MonitorMessageKind::None;
  stats_ = MonitorStats{};
  nextIndex_ = 0;
  lastIndex_ = 0;
}

}  // namespace scorpius::protocol
