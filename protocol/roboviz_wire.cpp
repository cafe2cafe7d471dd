#include "protocol/roboviz_wire.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace scorpius::protocol {
namespace {

// Reads one command at a time; every failure names the byte where the bad field starts.
class RvReader {
 public:
  RvReader(std::span<const std::uint8_t> bytes, std::string_view input)
      : bytes_(bytes), input_(input) {}

  [[nodiscard]] bool atEnd() const { return pos_ >= bytes_.size(); }
  [[nodiscard]] std::size_t pos() const { return pos_; }
  [[nodiscard]] const std::optional<RvDecodeError>& error() const { return error_; }

  std::uint8_t u8() {
    if (!need(1, "a byte")) return 0;
    return bytes_[pos_++];
  }
  double f6() {
    if (!need(6, "a 6-character float")) return 0.0;
    const std::string_view token(reinterpret_cast<const char*>(bytes_.data() + pos_), 6);
    const auto value = parseRoboVizFloat(token);
    if (!value) {
      fail(RvDropReason::BadFloat, "bad F6 float '" + printable(token) + "'");
      return 0.0;
    }
    pos_ += 6;
    return *value;
  }
  std::string str(const char* what) {
    if (error_) return {};
    const auto begin = bytes_.begin() + static_cast<std::ptrdiff_t>(pos_);
    const auto end = std::find(begin, bytes_.end(), std::uint8_t{0});
    if (end == bytes_.end()) {
      fail(RvDropReason::MissingTerminator, std::string(what) + " has no 0x00 terminator");
      return {};
    }
    std::string s(begin, end);
    pos_ += s.size() + 1;
    return s;
  }
  void fail(RvDropReason reason, const std::string& what) {
    if (error_) return;
    error_ =
        RvDecodeError{reason, pos_, std::string(input_) + ":" + std::to_string(pos_) + ": " + what};
  }

 private:
  bool need(std::size_t n, const char* what) {
    if (error_) return false;
    if (bytes_.size() - pos_ >= n) return true;
    fail(RvDropReason::Truncated, std::string("datagram ends before ") + what);
    return false;
  }
  static std::string printable(std::string_view token) {
    std::string out;
    for (const char c : token) out += (c >= 32 && c < 127) ? c : '?';
    return out;
  }

  std::span<const std::uint8_t> bytes_;
  std::string_view input_;
  std::size_t pos_ = 0;
  std::optional<RvDecodeError> error_;
};

Eigen::Vector3d readXyz(RvReader& in) {
  const double x = in.f6(), y = in.f6(), z = in.f6();
  return {x, y, z};
}

std::array<std::uint8_t, 4> readRgb(RvReader& in) {
  const std::uint8_t r = in.u8(), g = in.u8(), b = in.u8();
  return {r, g, b, 255};
}

std::optional<RoboVizCommand> readShape(RvReader& in, std::uint8_t sub) {
  RvShape s;
  switch (sub) {
    case 0: {
      s.kind = RvShapeKind::Circle;
      const double x = in.f6(), y = in.f6();
      s.points = {Eigen::Vector3d(x, y, 0.0)};
      s.size = in.f6();
      s.thickness = in.f6();
      break;
    }
    case 1:
      s.kind = RvShapeKind::Line;
      s.points = {readXyz(in), readXyz(in)};
      s.thickness = in.f6();
      break;
    case 2:
    case 3:
      s.kind = sub == 2 ? RvShapeKind::Point : RvShapeKind::Sphere;
      s.points = {readXyz(in)};
      s.size = in.f6();
      break;
    case 4: {
      s.kind = RvShapeKind::Polygon;
      const std::uint8_t n = in.u8();
      for (auto& c : s.rgba) c = in.u8();
      for (int i = 0; i < n && !in.error(); ++i) s.points.push_back(readXyz(in));
      s.set = in.str("polygon set name");
      return in.error() ? std::nullopt : std::optional<RoboVizCommand>(std::move(s));
    }
    default:
      in.fail(RvDropReason::UnknownSubtype, "unknown shape sub-type " + std::to_string(sub));
      return std::nullopt;
  }
  s.rgba = readRgb(in);
  s.set = in.str("shape set name");
  return in.error() ? std::nullopt : std::optional<RoboVizCommand>(std::move(s));
}

std::optional<RoboVizCommand> readAnnotation(RvReader& in, std::uint8_t sub) {
  if (sub == 0) {
    RvShape s;
    s.kind = RvShapeKind::Annotation;
    s.points = {readXyz(in)};
    s.rgba = readRgb(in);
    s.text = in.str("annotation text");
    s.set = in.str("annotation set name");
    return in.error() ? std::nullopt : std::optional<RoboVizCommand>(std::move(s));
  }
  if (sub == 1) {
    RvAgentAnnotation a;
    a.agent = decodeRoboVizAgent(in.u8());
    const auto rgb = readRgb(in);
    a.rgb = {rgb[0], rgb[1], rgb[2]};
    a.text = in.str("agent annotation text");
    return in.error() ? std::nullopt : std::optional<RoboVizCommand>(std::move(a));
  }
  if (sub == 2) {
    const RvAgentAnnotationClear c{decodeRoboVizAgent(in.u8())};
    return in.error() ? std::nullopt : std::optional<RoboVizCommand>(c);
  }
  in.fail(RvDropReason::UnknownSubtype, "unknown annotation sub-type " + std::to_string(sub));
  return std::nullopt;
}

std::optional<RoboVizCommand> readCommand(RvReader& in) {
  const std::size_t start = in.pos();
  const std::uint8_t type = in.u8();
  const std::uint8_t sub = in.u8();
  if (in.error()) return std::nullopt;
  switch (type) {
    case 0: {
      if (sub != 0) break;
      RvSwap swap{in.str("swap prefix")};
      return in.error() ? std::nullopt : std::optional<RoboVizCommand>(std::move(swap));
    }
    case 1:
      return readShape(in, sub);
    case 2:
      return readAnnotation(in, sub);
    case 3: {
      if (sub != 0) break;
      const RvSelectAgent select{decodeRoboVizAgent(in.u8())};
      return in.error() ? std::nullopt : std::optional<RoboVizCommand>(select);
    }
    default:
      in.fail(RvDropReason::UnknownType,
              "unknown command type " + std::to_string(type) + " at byte " + std::to_string(start));
      return std::nullopt;
  }
  in.fail(RvDropReason::UnknownSubtype,
          "unknown sub-type " + std::to_string(sub) + " of command type " + std::to_string(type));
  return std::nullopt;
}

}  // namespace

RvDecoded decodeRoboVizDatagram(std::span<const std::uint8_t> bytes, std::string_view inputName) {
  RvDecoded out;
  RvReader in(bytes, inputName);
  while (!in.atEnd()) {
    auto command = readCommand(in);
    if (!command) break;
    out.commands.push_back(std::move(*command));
  }
  out.error = in.error();
  return out;
}

std::array<char, 6> formatRoboVizFloat(double value) {
  // Beyond these the 6-character field silently drops digits (section 3's table).
  constexpr double kMax = 999999.0, kMin = -99999.0;
  if (!std::isfinite(value)) value = 0.0;
  value = std::clamp(value, kMin, kMax);
  char buffer[64];
  const auto res =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 6);
  std::array<char, 6> out{' ', ' ', ' ', ' ', ' ', ' '};
  const auto length = static_cast<std::size_t>(res.ptr - buffer);
  std::copy_n(buffer, std::min<std::size_t>(6, length), out.begin());
  return out;
}

std::optional<double> parseRoboVizFloat(std::string_view token) {
  while (!token.empty() && token.front() == ' ') token.remove_prefix(1);
  while (!token.empty() && token.back() == ' ') token.remove_suffix(1);
  std::size_t i = 0;
  if (i < token.size() && (token[i] == '+' || token[i] == '-')) ++i;
  const std::size_t digitsStart = i;
  while (i < token.size() && token[i] >= '0' && token[i] <= '9') ++i;
  if (i == digitsStart) return std::nullopt;
  if (i < token.size() && token[i] == '.') {
    ++i;
    while (i < token.size() && token[i] >= '0' && token[i] <= '9') ++i;
  }
  if (i != token.size()) return std::nullopt;
  std::string_view digits = token;
  if (digits.front() == '+') digits.remove_prefix(1);
  if (digits.back() == '.') digits.remove_suffix(1);
  double value = 0.0;
  const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (res.ec != std::errc() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::uint8_t encodeRoboVizAgent(PlayerId agent) {
  const int unum = std::clamp<int>(agent.unum, 1, 128);
  return static_cast<std::uint8_t>(agent.side == Side::Right ? unum + 127 : unum - 1);
}

PlayerId decodeRoboVizAgent(std::uint8_t byte) {
  return PlayerId{(byte >> 7) != 0 ? Side::Right : Side::Left,
                  static_cast<std::uint8_t>((byte & 0x7F) + 1)};
}

}  // namespace scorpius::protocol
