#pragma once
// RoboViz drawing datagrams (roboviz-drawing-protocol.md): the ten standard commands as plain
// data, a decoder with RoboViz's semantics (execute what parsed, drop the rest on the first
// error) and the inverse encoder, which packs commands into datagrams of at most 512 bytes.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "soccer/result.h"
#include "soccer/side.h"

namespace scorpius::protocol {

inline constexpr std::size_t kRoboVizDatagramLimit = 512;  // DrawComm BUFFER_SIZE (section 1)
inline constexpr int kRoboVizPort = 32769;

enum class RvShapeKind : std::uint8_t { Circle, Line, Point, Sphere, Polygon, Annotation };

// One drawable item of a set. Field use per kind (section 4):
//   Circle: points[0] = (x, y, 0), size = radius (m), thickness (px)
//   Line: points[0..1], thickness (px)      Point: points[0], size (px)
//   Sphere: points[0], size = radius (m)    Polygon: points (convex), rgba with alpha
//   Annotation: points[0], text
// Colours are the wire's bytes; only polygons carry alpha (others keep 255).
struct RvShape {
  RvShapeKind kind = RvShapeKind::Line;
  std::vector<Eigen::Vector3d> points;
  double size = 0.0;
  double thickness = 0.0;
  std::array<std::uint8_t, 4> rgba{255, 255, 255, 255};
  std::string text;
  std::string set;
  friend bool operator==(const RvShape&, const RvShape&) = default;
};

struct RvSwap {  // type 0 sub 0: swap every set whose name starts with prefix ("" = all)
  std::string prefix;
  friend bool operator==(const RvSwap&, const RvSwap&) = default;
};
struct RvAgentAnnotation {  // type 2 sub 1: one text per agent, persists until cleared
  PlayerId agent;
  std::array<std::uint8_t, 3> rgb{255, 255, 255};
  std::string text;
  friend bool operator==(const RvAgentAnnotation&, const RvAgentAnnotation&) = default;
};
struct RvAgentAnnotationClear {  // type 2 sub 2
  PlayerId agent;
  friend bool operator==(const RvAgentAnnotationClear&, const RvAgentAnnotationClear&) = default;
};
struct RvSelectAgent {  // type 3 sub 0: camera selection
  PlayerId agent;
  friend bool operator==(const RvSelectAgent&, const RvSelectAgent&) = default;
};

using RoboVizCommand =
    std::variant<RvShape, RvSwap, RvAgentAnnotation, RvAgentAnnotationClear, RvSelectAgent>;

// Why a datagram's tail was dropped. One counter per reason in the receivers.
enum class RvDropReason : std::uint8_t {
  Truncated,          // the datagram ends inside a command
  BadFloat,           // an F6 token that is not [+-]digits[.digits] or not finite
  UnknownType,        // top-level type > 3
  UnknownSubtype,     // a sub-type stock RoboViz does not know
  MissingTerminator,  // a string without its 0x00
};
inline constexpr std::size_t kRvDropReasonCount = 5;
inline constexpr std::array<std::string_view, kRvDropReasonCount> kRvDropReasonNames = {
    "truncated", "bad-float", "unknown-type", "unknown-subtype", "missing-terminator"};

struct RvDecodeError {
  RvDropReason reason = RvDropReason::Truncated;
  std::size_t offset = 0;  // byte of the failing command's field
  std::string message;     // "<input>:<offset>: <what>" one line
};

// Commands that parsed before the first error, in order, plus that error if any.
struct RvDecoded {
  std::vector<RoboVizCommand> commands;
  std::optional<RvDecodeError> error;
};

RvDecoded decodeRoboVizDatagram(std::span<const std::uint8_t> bytes,
                                std::string_view inputName = "roboviz");

// F6: C-locale "%6f" truncated to 6 characters, after clamping into the representable range
// and replacing NaN/inf by 0 (section 3, sender rules).
std::array<char, 6> formatRoboVizFloat(double value);
// The receiver's rule: trim spaces, accept [+-]?digits[.digits], finite only.
std::optional<double> parseRoboVizFloat(std::string_view token);

std::uint8_t encodeRoboVizAgent(PlayerId agent);  // left unum-1, right unum+127
PlayerId decodeRoboVizAgent(std::uint8_t byte);

// One command's bytes; an error when a polygon has more than 255 vertices or a string holds 0x00.
Result<std::vector<std::uint8_t>> encodeRoboVizCommand(const RoboVizCommand& command);
// Packs commands, in order, into datagrams of at most `limit` bytes; an error when a single
// command is larger than the limit.
Result<std::vector<std::vector<std::uint8_t>>> encodeRoboVizDatagrams(
    std::span<const RoboVizCommand> commands, std::size_t limit = kRoboVizDatagramLimit);

}  // namespace scorpius::protocol
