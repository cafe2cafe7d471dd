// Wire images of perceptor and effector messages (wire_image.h). Each check below names the
// reader's rule (agent_percept_reader.cpp, agent_effectors.cpp) that makes it necessary.

#include "protocol/wire_image.h"

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <string_view>
#include <variant>

#include "protocol/fixed_number.h"
#include "protocol/sexpr_number.h"
#include "protocol/sexpr_reader.h"

namespace scorpius::protocol {
namespace {

// Integers the readers take back unchanged: they refuse |n| > 1e9 (kMaxWholeNumber).
constexpr int kMaxWhole = 1'000'000'000;

// One token of the tokenizer: not empty, every byte an atom byte (no space, parenthesis or
// control byte).
bool isPlainAtom(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (classify(c) != ByteClass::Atom) return false;
  }
  return true;
}

bool isWhole(int n) {
  return n >= -kMaxWhole && n <= kMaxWhole;
}

bool finite(const Polar& p) {
  return std::isfinite(p.dist_m) && std::isfinite(p.horizontal_deg) &&
         std::isfinite(p.vertical_deg);
}

// A sphere player, (P (team X) (id n) (pol ...)): the readers give every other form the same
// fields too, but a Nao's named parts would need the keyword checks of each part name.
// `teamIsPlain`: its team name equals one already checked (a See lists runs of two teams).
bool hasPlainText(const SeenPlayer& p, bool teamIsPlain) {
  if (!(teamIsPlain || isPlainAtom(p.team)) || !isWhole(p.id) || p.parts.size() != 1) {
    return false;
  }
  return p.parts[0].name.empty() && finite(p.parts[0].pol);
}

// "P", "B", "L" and "mypos" lead the reader's other (See ...) entries.
bool isLandmarkName(std::string_view name) {
  return isPlainAtom(name) && name != "P" && name != "B" && name != "L" && name != "mypos";
}

bool hasPlainText(const Vision& v) {
  for (const auto& l : v.landmarks) {
    if (!isLandmarkName(l.name) || !finite(l.pol)) return false;
  }
  if (v.ball && !finite(*v.ball)) return false;
  const std::string* plainTeam = nullptr;  // the last player's, found plain
  for (const auto& p : v.players) {
    if (!hasPlainText(p, plainTeam && p.team == *plainTeam)) return false;
    plainTeam = &p.team;
  }
  for (const auto& l : v.lines) {
    if (!finite(l.a) || !finite(l.b)) return false;
  }
  if (v.myPos_m) {
    for (double x : *v.myPos_m) {
      if (!std::isfinite(x)) return false;
    }
  }
  return true;
}

// (hear [team] t self|dir msg): an empty team is no atom, so it is left out and the reader
// sees three arguments, which is the same message.
bool hasPlainText(const HeardMessage& h) {
  if (!h.team.empty() && !isPlainAtom(h.team)) return false;
  if (!std::isfinite(h.gameTime_s) || !isPlainAtom(h.message)) return false;
  return h.self || std::isfinite(h.direction_deg);
}

bool hasPlainText(const Percept& p) {
  if (!std::isfinite(p.serverTime_s)) return false;
  if (const auto& gs = p.gameState) {
    if ((gs->unum && !isWhole(*gs->unum)) || !isWhole(gs->scoreLeft) || !isWhole(gs->scoreRight) ||
        !std::isfinite(gs->gameTime_s) ||
        static_cast<std::size_t>(gs->playMode) >= kPlayModeCount ||
        playModeFromName(playModeName(gs->playMode)) != gs->playMode) {
      return false;
    }
  }
  for (const auto& h : p.heard) {
    if (!hasPlainText(h)) return false;
  }
  if (const auto& a = p.agentState) {
    if (!isWhole(a->pan_deg) || !isWhole(a->tilt_deg) || !std::isfinite(a->battery) ||
        !std::isfinite(a->temperature)) {
      return false;
    }
  }
  return !p.vision || hasPlainText(*p.vision);
}

// Only called on finite values, which always have an image.
void fixed(double& v) {
  (void)fixedImage(v, v);
}

void fixed(Polar& p) {
  fixed(p.dist_m);
  fixed(p.horizontal_deg);
  fixed(p.vertical_deg);
}

void imageVision(Vision& v) {
  for (auto& l : v.landmarks) fixed(l.pol);
  if (v.ball) fixed(*v.ball);
  for (auto& p : v.players) fixed(p.parts[0].pol);
  for (auto& l : v.lines) {
    fixed(l.a);
    fixed(l.b);
  }
  if (v.myPos_m) {
    for (double& x : *v.myPos_m) fixed(x);
  }
}

// writeEffectors' number text ("%g", 6 significant digits) read back, through the text.
// A short decimal (no exponent, at most 15 digits) is the exact mantissa divided once by an
// exact power of ten, correctly rounded, so parseDouble's (from_chars) value as well.
double effectorNumberViaText(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v, std::chars_format::general, 6).ptr;
  const std::string_view atom(text, static_cast<std::size_t>(end - text));
  double read = 0;
  if (scanShortDouble(atom, read)) return read;
  return parseDouble(atom).value_or(read);
}

// The same value for a finite v without the text. The text is v rounded to six significant
// digits, D = m * 10^(e-5) with m the integer nearest |v| * 10^(5-e); the reader rounds D
// once, which is what one IEEE multiplication or division of the exact m by the exact power
// 10^|5-e| does. Where the product's own rounding could move m (within 1e-6 of a tie), where
// |v| * 10^(5-e) is not in [1e5, 999999] (a misjudged decade, or a round-up to 10^6) or the
// power is not exact, the text decides.
double effectorNumber(double v) {
  static constexpr double kPow10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                        1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                        1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  if (v == 0) return v;  // "0" or "-0"
  const double a = std::abs(v);
  const int k = 5 - static_cast<int>(std::floor(std::log10(a)));
  if (k < -22 || k > 22) return effectorNumberViaText(v);
  const double scale = kPow10[k < 0 ? -k : k];
  const double p = k >= 0 ? a * scale : a / scale;
  const double m = std::nearbyint(p);
  if (!(p >= 1e5 && p <= 999999.0) || std::abs(std::abs(p - m) - 0.5) < 1e-6) {
    return effectorNumberViaText(v);
  }
  const double image = k >= 0 ? m / scale : m * scale;
  return v < 0 ? -image : image;
}

// The longest number appendNumber writes, with its leading space.
constexpr std::size_t kNumberBytes = 14;

// Whether one command has an image (the kinds readCommonEffectors reads, finite numbers, a
// say message that is one atom), adding its text length bound to `bytes`.
struct HasImage {
  std::size_t& bytes;
  bool numbers(std::string_view head, std::initializer_list<double> values) const {
    for (double v : values) {
      if (!std::isfinite(v)) return false;
    }
    bytes += head.size() + 2 + kNumberBytes * values.size();
    return true;
  }
  bool operator()(const BeamCommand& c) const { return numbers("beam", {c.x_m, c.y_m, c.rot_deg}); }
  bool operator()(const DriveCommand& c) const { return numbers("drive", {c.x, c.y, c.z}); }
  bool operator()(const KickCommand& c) const {
    return numbers("kick", {c.elevation_deg, c.power});
  }
  bool operator()(const PanTiltCommand& c) const {
    return numbers("pantilt", {c.pan_deg, c.tilt_deg});
  }
  bool operator()(const SayCommand& c) const {
    bytes += c.message.size() + 6;
    return isPlainAtom(c.message);
  }
  bool operator()(const CatchCommand&) const { return numbers("catch", {}); }
  bool operator()(const SynCommand&) const { return numbers("syn", {}); }
  bool operator()(const SceneCommand&) const { return false; }
  bool operator()(const InitCommand&) const { return false; }
  bool operator()(const JointCommand&) const { return false; }
};

// A command's numbers replaced by their read-back values (only after HasImage said yes).
struct TakeImage {
  static void of(std::initializer_list<double*> values) {
    for (double* v : values) *v = effectorNumber(*v);
  }
  void operator()(BeamCommand& c) const { of({&c.x_m, &c.y_m, &c.rot_deg}); }
  void operator()(DriveCommand& c) const { of({&c.x, &c.y, &c.z}); }
  void operator()(KickCommand& c) const { of({&c.elevation_deg, &c.power}); }
  void operator()(PanTiltCommand& c) const { of({&c.pan_deg, &c.tilt_deg}); }
  void operator()(auto&) const {}  // no numbers, or no image at all
};

}  // namespace

bool toWireImage(Percept& p) {
  if (!hasPlainText(p)) return false;
  fixed(p.serverTime_s);
  if (p.gameState) fixed(p.gameState->gameTime_s);
  for (auto& h : p.heard) {
    fixed(h.gameTime_s);
    if (h.self) {
      h.direction_deg = 0;  // not on the wire: the reader leaves its default
    } else {
      fixed(h.direction_deg);
    }
  }
  if (p.agentState) {
    fixed(p.agentState->battery);
    fixed(p.agentState->temperature);
  }
  if (p.vision) imageVision(*p.vision);
  p.otherPerceptors = 0;  // the writer writes no other perceptors
  return true;
}

bool toWireImage(std::vector<Effector>& commands, std::size_t maxTextBytes) {
  std::size_t bytes = 0;
  for (const auto& c : commands) {
    if (!std::visit(HasImage{bytes}, c)) return false;
  }
  if (bytes > maxTextBytes) return false;
  for (auto& c : commands) std::visit(TakeImage{}, c);
  return true;
}

}  // namespace scorpius::protocol
