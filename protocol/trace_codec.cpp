#include "protocol/trace_codec.h"

#include <bit>
#include <concepts>
#include <cstring>
#include <optional>
#include <type_traits>

namespace scorpius::protocol {
namespace {

constexpr std::uint8_t kMagic0 = 'S', kMagic1 = 'T';
constexpr std::uint8_t kFlagTrimmed = 1;
constexpr std::size_t kMaxCount = 65535;

template <typename E>
constexpr unsigned enumCount() {
  if constexpr (std::is_same_v<E, PassType>) return 3;
  if constexpr (std::is_same_v<E, Refusal>) return 13;
  if constexpr (std::is_same_v<E, MarkMode>) return 2;
  if constexpr (std::is_same_v<E, Side>) return 3;
}

template <typename S, typename T>
concept Is = std::is_same_v<std::remove_const_t<S>, T>;

// One field list per struct, shared by the writer and the reader, so each is the other's
// inverse by construction. Fields go in declaration order.
template <typename A, Is<ShootToPositionTrace> S>
void describe(A& a, S& s) {
  a(s.target_m), a(s.ok), a(s.refusal), a(s.distance_m), a(s.minElevation_rad);
  a(s.elevation_rad), a(s.power), a(s.launchSpeed_mps), a(s.arrivalSpeed_mps);
}
template <typename A, Is<ShootTargetTrace> S>
void describe(A& a, S& s) {
  a(s.ok), a(s.refusal), a(s.shot), a(s.Tg_s), a(s.Tb_s), a(s.Tr_s), a(s.dt_s), a(s.goalie);
}
template <typename A, Is<ShootTrace> S>
void describe(A& a, S& s) {
  a(s.evaluated), a(s.ok), a(s.chosen), a(s.targets);
}
template <typename A, Is<PassOpponentTrace> S>
void describe(A& a, S& s) {
  a(s.opponent), a(s.p_m), a(s.t_s), a(s.t1_s), a(s.intercepts);
}
template <typename A, Is<PassCandidateTrace> S>
void describe(A& a, S& s) {
  a(s.receiver), a(s.type), a(s.target_m), a(s.ok), a(s.refusal), a(s.shot);
  a(s.maxPassError_rad), a(s.t1_s), a(s.t2_s), a(s.ballTime_s), a(s.secureTime_s);
  a(s.receiverMargin_s), a(s.risk), a(s.opponents);
}
template <typename A, Is<PassTrace> S>
void describe(A& a, S& s) {
  a(s.evaluated), a(s.chosen), a(s.candidates);
}
template <typename A, Is<DribbleTrace> S>
void describe(A& a, S& s) {
  a(s.evaluated), a(s.ok), a(s.refusal), a(s.apex_m), a(s.direction_rad), a(s.halfAngle_rad);
  a(s.secureDistance_m), a(s.opponentsInCone), a(s.t1_s), a(s.predictedBall_m);
  a(s.nearestAfterT1);
}
template <typename A, Is<MarkCandidateTrace> S>
void describe(A& a, S& s) {
  a(s.opponent), a(s.pos_m), a(s.alreadyMarked), a(s.reachTime_s), a(s.threat);
}
template <typename A, Is<MarkTrace> S>
void describe(A& a, S& s) {
  a(s.evaluated), a(s.ok), a(s.refusal), a(s.areaMin_m), a(s.areaMax_m), a(s.mode);
  a(s.opponent), a(s.markPoint_m), a(s.candidates);
}
template <typename A, Is<StrategyTrace> S>
void describe(A& a, S& s) {
  a(s.evaluated), a(s.membership), a(s.chosen), a(s.crispOutput), a(s.firedRules);
  a(s.homePosition_m), a(s.areaMin_m), a(s.areaMax_m);
}
template <typename A, Is<CheckTrace> S>
void describe(A& a, S& s) {
  a(s.name), a(s.applies), a(s.reason);
}
template <typename A, Is<SkillTrace> S>
void describe(A& a, S& s) {
  a(s.skill), a(s.state), a(s.stateCycles);
}
template <typename A, Is<BallState> S>
void describe(A& a, S& s) {
  a(s.pos_m), a(s.vel_mps);
}
template <typename A, Is<PlayerId> S>
void describe(A& a, S& s) {
  a(s.side), a(s.unum);
}
template <typename A, Is<DecisionTrace> S>
void describe(A& a, S& s) {
  a(s.player), a(s.cycle), a(s.time_s), a(s.action), a(s.reason), a(s.selfPos_m), a(s.ball);
  a(s.ballConfidence), a(s.ballPath_m), a(s.pathStep_s), a(s.isNearestToBall);
  a(s.ballOwnership), a(s.shoot), a(s.pass), a(s.dribble), a(s.mark), a(s.strategy);
  a(s.checks), a(s.skills), a(s.say);
}

class Writer {
 public:
  template <typename T>
  void operator()(const T& v) {
    if constexpr (std::is_same_v<T, bool>) {
      bytes.push_back(v ? 1 : 0);
    } else if constexpr (std::is_enum_v<T> || std::is_same_v<T, std::uint8_t>) {
      bytes.push_back(static_cast<std::uint8_t>(v));
    } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>) {
      raw(static_cast<std::uint64_t>(static_cast<std::int64_t>(v)), sizeof(T));
    } else if constexpr (std::is_same_v<T, double>) {
      raw(std::bit_cast<std::uint64_t>(v), 8);
    } else if constexpr (std::is_same_v<T, Eigen::Vector2d> || std::is_same_v<T, Eigen::Vector3d>) {
      for (int i = 0; i < v.size(); ++i) (*this)(v[i]);
    } else if constexpr (std::is_same_v<T, std::array<double, 4>>) {
      for (const double d : v) (*this)(d);
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (count(v.size(), "string")) bytes.insert(bytes.end(), v.begin(), v.end());
    } else if constexpr (requires {
                           v.begin();
                           v.size();
                         }) {
      if (count(v.size(), "list"))
        for (const auto& e : v) (*this)(e);
    } else {
      describe(*this, v);
    }
  }
  std::vector<std::uint8_t> bytes;
  std::optional<std::string> error;

 private:
  void raw(std::uint64_t v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  bool count(std::size_t n, const char* what) {
    if (n > kMaxCount && !error) error = std::string(what) + " of " + std::to_string(n);
    const std::size_t c = std::min(n, kMaxCount);
    raw(c, 2);
    return n <= kMaxCount;
  }
};

class Reader {
 public:
  Reader(std::span<const std::uint8_t> b, std::size_t start) : bytes(b), pos(start) {}

  template <typename T>
  void operator()(T& v) {
    if (error) return;
    if constexpr (std::is_same_v<T, bool>) {
      const std::uint8_t b = byte();
      if (b > 1) failAtPrevious("bool byte " + std::to_string(b));
      v = b == 1;
    } else if constexpr (std::is_enum_v<T>) {
      const std::uint8_t b = byte();
      if (b >= enumCount<T>()) failAtPrevious("enum value " + std::to_string(b) + " out of range");
      v = static_cast<T>(b);
    } else if constexpr (std::is_same_v<T, std::uint8_t>) {
      v = byte();
    } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::int64_t>) {
      // Two's complement: the low sizeof(T) bytes cast back give the signed value (C++20).
      v = static_cast<T>(raw(sizeof(T)));
    } else if constexpr (std::is_same_v<T, double>) {
      v = std::bit_cast<double>(raw(8));
    } else if constexpr (std::is_same_v<T, Eigen::Vector2d> || std::is_same_v<T, Eigen::Vector3d>) {
      for (int i = 0; i < v.size(); ++i) (*this)(v[i]);
    } else if constexpr (std::is_same_v<T, std::array<double, 4>>) {
      for (double& d : v) (*this)(d);
    } else if constexpr (std::is_same_v<T, std::string>) {
      const std::size_t n = raw(2);
      if (!need(n, "string bytes")) return;
      v.assign(reinterpret_cast<const char*>(bytes.data() + pos), n);
      pos += n;
    } else if constexpr (requires { v.resize(1); }) {
      const std::size_t n = raw(2);
      v.clear();
      for (std::size_t i = 0; i < n && !error; ++i) (*this)(v.emplace_back());
    } else {
      describe(*this, v);
    }
  }
  void fail(const std::string& what) {
    if (!error) error = std::pair{pos, what};
  }
  void failAtPrevious(const std::string& what) {  // the byte just read was wrong
    if (!error) error = std::pair{pos - 1, what};
  }

  std::span<const std::uint8_t> bytes;
  std::size_t pos;
  std::optional<std::pair<std::size_t, std::string>> error;

 private:
  bool need(std::size_t n, const char* what) {
    if (error) return false;
    if (bytes.size() - pos >= n) return true;
    fail(std::string("record ends inside ") + what);
    return false;
  }
  std::uint8_t byte() { return need(1, "a byte") ? bytes[pos++] : 0; }
  std::uint64_t raw(std::size_t n) {
    if (!need(n, "a number")) return 0;
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= std::uint64_t{bytes[pos + i]} << (8 * i);
    pos += n;
    return v;
  }
};

Result<std::vector<std::uint8_t>> encodeWithFlags(const DecisionTrace& trace, std::uint8_t flags) {
  Writer w;
  w.bytes = {kMagic0, kMagic1, kTraceFormatVersion, flags};
  w(trace);
  if (w.error)
    return Error{"trace encoder: player " + std::to_string(trace.player.unum) + " cycle " +
                 std::to_string(trace.cycle) + ": " + *w.error + " entries is over 65535"};
  return std::move(w.bytes);
}

DecisionTrace trimmedCopy(const DecisionTrace& trace) {
  DecisionTrace t = trace;
  t.strategy.firedRules.clear();
  t.checks.clear();
  t.mark.candidates.clear();
  for (auto& c : t.pass.candidates) c.opponents.clear();
  return t;
}

std::string at(std::string_view input, std::size_t offset, const std::string& what) {
  return std::string(input) + ":" + std::to_string(offset) + ": " + what;
}

}  // namespace

Result<std::vector<std::uint8_t>> encodeTrace(const DecisionTrace& trace) {
  return encodeWithFlags(trace, 0);
}

Result<EncodedTrace> encodeTraceDatagram(const DecisionTrace& trace, std::size_t limit) {
  auto full = encodeWithFlags(trace, 0);
  if (full && full->size() <= limit) return EncodedTrace{std::move(*full), false};
  auto trimmed = encodeWithFlags(trimmedCopy(trace), kFlagTrimmed);
  if (!trimmed) return trimmed.error();
  if (trimmed->size() > limit) {
    return Error{"trace encoder: player " + std::to_string(trace.player.unum) + " cycle " +
                 std::to_string(trace.cycle) + ": " + std::to_string(trimmed->size()) +
                 " bytes even trimmed, over the " + std::to_string(limit) + "-byte limit"};
  }
  return EncodedTrace{std::move(*trimmed), true};
}

Result<DecisionTrace> decodeTrace(std::span<const std::uint8_t> bytes, std::string_view inputName) {
  if (bytes.size() < 4) return Error{at(inputName, bytes.size(), "record shorter than its header")};
  if (bytes[0] != kMagic0 || bytes[1] != kMagic1) {
    return Error{at(inputName, 0, "not a decision trace (magic is not \"ST\")")};
  }
  if (bytes[2] != kTraceFormatVersion) {
    return Error{at(inputName, 2,
                    "trace format version " + std::to_string(bytes[2]) + ", this build reads " +
                        std::to_string(kTraceFormatVersion))};
  }
  if ((bytes[3] & ~kFlagTrimmed) != 0) return Error{at(inputName, 3, "unknown flag bits")};
  Reader r(bytes, 4);
  DecisionTrace trace;
  r(trace);
  if (r.error) return Error{at(inputName, r.error->first, r.error->second)};
  if (r.pos != bytes.size()) {
    return Error{at(inputName, r.pos,
                    std::to_string(bytes.size() - r.pos) + " trailing bytes after the trace")};
  }
  return trace;
}

TraceFileWriter::TraceFileWriter(std::filesystem::path path) : path_(std::move(path)) {}

Result<TraceFileWriter> TraceFileWriter::open(const std::filesystem::path& path) {
  TraceFileWriter writer(path);
  writer.out_.open(path, std::ios::binary | std::ios::trunc);
  if (!writer.out_) return Error{path.string() + ": cannot open for writing"};
  writer.out_.write(kTraceFileMagic.data(), static_cast<std::streamsize>(kTraceFileMagic.size()));
  if (!writer.out_) return Error{path.string() + ": cannot write the header"};
  return writer;
}

Status TraceFileWriter::write(const DecisionTrace& trace) {
  auto bytes = encodeTrace(trace);
  if (!bytes) return bytes.error();
  std::array<char, 4> length{};
  for (std::size_t i = 0; i < 4; ++i) length[i] = static_cast<char>(bytes->size() >> (8 * i));
  out_.write(length.data(), 4);
  out_.write(reinterpret_cast<const char*>(bytes->data()),
             static_cast<std::streamsize>(bytes->size()));
  if (!out_) return Error{path_.string() + ": write failed"};
  return Ok{};
}

Status TraceFileWriter::flush() {
  out_.flush();
  if (!out_) return Error{path_.string() + ": flush failed"};
  return Ok{};
}

Result<std::vector<DecisionTrace>> decodeTraceFile(std::span<const std::uint8_t> bytes,
                                                   std::string_view inputName) {
  const auto magic = kTraceFileMagic;
  if (bytes.size() < magic.size() || std::memcmp(bytes.data(), magic.data(), magic.size()) != 0) {
    return Error{at(inputName, 0, "not a trace file (no \"SCTRACE1\" header)")};
  }
  std::vector<DecisionTrace> traces;
  std::size_t pos = magic.size();
  while (pos < bytes.size()) {
    if (bytes.size() - pos < 4) return Error{at(inputName, pos, "file ends inside a length")};
    std::size_t n = 0;
    for (std::size_t i = 0; i < 4; ++i) n |= std::size_t{bytes[pos + i]} << (8 * i);
    if (bytes.size() - pos - 4 < n) return Error{at(inputName, pos, "file ends inside a record")};
    auto trace = decodeTrace(bytes.subspan(pos + 4, n), "record");
    if (!trace) {
      return Error{at(inputName, pos + 4,
                      "in record " + std::to_string(traces.size()) + ": " + trace.error().message)};
    }
    traces.push_back(std::move(*trace));
    pos += 4 + n;
  }
  return traces;
}

Result<std::vector<DecisionTrace>> readTraceFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open"};
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
  return decodeTraceFile(bytes, path.string());
}

}  // namespace scorpius::protocol
