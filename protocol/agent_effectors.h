#pragma once
// Effector commands of the sphere-agent body in rcssserver3d syntax (simspark-protocols.md
// sections 4.5 and 5.2). The server reads them with parseEffectors; an agent writes them with
// writeEffectors, its exact inverse. Angles are degrees here because the wire says degrees.

#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "soccer/result.h"

namespace scorpius::protocol {

struct SceneCommand {  // (scene <path> [type])
  std::string path;
  int robotType = -1;  // -1: not given
  friend bool operator==(const SceneCommand&, const SceneCommand&) = default;
};
struct InitCommand {  // (init (unum n)(teamname X)); unum 0 = the server picks
  int unum = 0;
  std::string teamName;
  friend bool operator==(const InitCommand&, const InitCommand&) = default;
};
struct BeamCommand {  // (beam x y rotDeg), own-side frame
  double x_m = 0, y_m = 0, rot_deg = 0;
  friend bool operator==(const BeamCommand&, const BeamCommand&) = default;
};
struct DriveCommand {  // (drive fx fy fz), force vector in power units, own-side frame
  double x = 0, y = 0, z = 0;
  friend bool operator==(const DriveCommand&, const DriveCommand&) = default;
};
struct KickCommand {  // (kick elevationDeg power)
  double elevation_deg = 0, power = 0;
  friend bool operator==(const KickCommand&, const KickCommand&) = default;
};
struct PanTiltCommand {  // (pantilt dPanDeg dTiltDeg), relative
  double pan_deg = 0, tilt_deg = 0;
  friend bool operator==(const PanTiltCommand&, const PanTiltCommand&) = default;
};
struct SayCommand {  // (say msg)
  std::string message;
  friend bool operator==(const SayCommand&, const SayCommand&) = default;
};
struct CatchCommand {  // (catch)
  friend bool operator==(const CatchCommand&, const CatchCommand&) = default;
};
struct JointCommand {  // (he1 v), (lle3 v) ...: a Nao hinge velocity in rad/s (section 4.5)
  std::string joint;
  double velocity_radps = 0;
  friend bool operator==(const JointCommand&, const JointCommand&) = default;
};
struct SynCommand {  // (syn): end of this cycle's commands in sync mode
  friend bool operator==(const SynCommand&, const SynCommand&) = default;
};

using Effector = std::variant<SceneCommand, InitCommand, BeamCommand, DriveCommand, KickCommand,
                              PanTiltCommand, SayCommand, CatchCommand, JointCommand, SynCommand>;

// Nao hinge effector names: he1 he2, lae1..4, rae1..4, lle1..7, rle1..7. The sphere body has
// none; the reader accepts them so any agent's traffic parses, and the embedded server counts them.
bool isNaoJointEffector(std::string_view name);

// One effector message (several commands, e.g. "(drive 1 0 0)(say hi)(syn)"). Any unknown
// command or bad argument rejects the whole message with "<source>: byte N: ..." so the server
// can count and refuse it. Numbers must be finite.
Result<std::vector<Effector>> parseEffectors(std::string_view message,
                                             std::string_view source = "effector message");

// The inverse of parseEffectors: numbers printed as ostream prints them, no separators.
std::string writeEffectors(std::span<const Effector> commands);
void appendEffector(std::string& out, const Effector& command);

// Say messages the server accepts: 1..20 printable bytes 0x21..0x7E other than '(' and ')'
// (simspark-protocols.md section 4.6).
bool isValidSayMessage(std::string_view message, std::size_t maxLength = 20);

}  // namespace scorpius::protocol
