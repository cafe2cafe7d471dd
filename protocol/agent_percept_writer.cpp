// appendPercept: the server-side writer of perceptor messages (agent_perceptors.h). The layout
// copies rcssserver3d 0.7.3 byte for byte (fixtures/rcssserver3d-sphereagent-sample.txt).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "protocol/agent_perceptors.h"

namespace scorpius::protocol {
namespace {

// printf("%.2f") without printf: perceptor text is the embedded server's hottest path. Values
// near a rounding tie, huge or non-finite go to snprintf, so the output is always identical.
void appendFixed(std::string& out, double v) {
  const double scaled = v * 100.0;
  const double rounded = std::nearbyint(scaled);
  if (!std::isfinite(v) || std::abs(scaled) > 1e15 ||
      std::abs(std::abs(scaled - rounded) - 0.5) < 1e-6) {
    // "%.2f" of the largest double is 313 characters ("-", 309 digits, ".00").
    char buf[320];
    const int n = std::snprintf(buf, sizeof buf, "%.2f", v);
    out.append(buf, std::min(static_cast<std::size_t>(n), sizeof buf - 1));
    return;
  }
  if (std::signbit(v)) out += '-';
  auto cents = static_cast<std::uint64_t>(std::abs(rounded));
  char digits[24];
  int n = 0;
  const std::uint64_t whole = cents / 100, frac = cents % 100;
  std::uint64_t w = whole;
  do {
    digits[n++] = static_cast<char>('0' + w % 10);
    w /= 10;
  } while (w > 0);
  while (n > 0) out += digits[--n];
  out += '.';
  out += static_cast<char>('0' + frac / 10);
  out += static_cast<char>('0' + frac % 10);
}

// Integers as std::to_string writes them, without a temporary string.
void appendInt(std::string& out, int v) {
  char buf[16];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void appendPolar(std::string& out, const Polar& p) {
  out += "(pol ";
  appendFixed(out, p.dist_m);
  out += ' ';
  appendFixed(out, p.horizontal_deg);
  out += ' ';
  appendFixed(out, p.vertical_deg);
  out += ')';
}

void appendGameState(std::string& out, const GameStatePercept& gs) {
  out += "(GS ";
  if (gs.unum) {
    out += "(unum ";
    appendInt(out, *gs.unum);
    out += ") ";
  }
  // The reader takes a (unum n) without (team ...) and leaves the side Unknown, which has no
  // wire name: write the team only when it is known, so the text parses again.
  if (gs.team != Side::Unknown) {
    out += "(team ";
    out += sideName(gs.team);
    out += ") ";
  }
  out += "(sl ";
  appendInt(out, gs.scoreLeft);
  out += ") (sr ";
  appendInt(out, gs.scoreRight);
  out += ") (t ";
  appendFixed(out, gs.gameTime_s);
  out += ") (pm ";
  out += playModeName(gs.playMode);
  out += "))";
}

void appendHear(std::string& out, const HeardMessage& h) {
  out += "(hear ";
  if (!h.team.empty()) {
    out += h.team;
    out += ' ';
  }
  appendFixed(out, h.gameTime_s);
  out += ' ';
  if (h.self) {
    out += "self";
  } else {
    appendFixed(out, h.direction_deg);
  }
  out += ' ';
  out += h.message;
  out += ')';
}

void appendPlayer(std::string& out, const SeenPlayer& p) {
  out += " (P (team ";
  out += p.team;
  out += ") (id ";
  appendInt(out, p.id);
  out += ')';
  for (const auto& part : p.parts) {
    out += ' ';
    if (!part.name.empty()) {
      out += '(';
      out += part.name;
      out += ' ';
    }
    appendPolar(out, part.pol);
    if (!part.name.empty()) out += ')';
  }
  out += ')';
}

void appendVision(std::string& out, const Vision& v) {
  out += "(See";
  for (const auto& l : v.landmarks) {
    out += " (";
    out += l.name;
    out += ' ';
    appendPolar(out, l.pol);
    out += ')';
  }
  if (v.ball) {
    out += " (B ";
    appendPolar(out, *v.ball);
    out += ')';
  }
  for (const auto& p : v.players) appendPlayer(out, p);
  for (const auto& l : v.lines) {
    out += " (L ";
    appendPolar(out, l.a);
    out += ' ';
    appendPolar(out, l.b);
    out += ')';
  }
  if (v.myPos_m) {
    out += " (mypos ";
    appendFixed(out, (*v.myPos_m)[0]);
    out += ' ';
    appendFixed(out, (*v.myPos_m)[1]);
    out += ' ';
    appendFixed(out, (*v.myPos_m)[2]);
    out += ')';
  }
  out += ')';
}

}  // namespace

void appendPercept(std::string& out, const Percept& percept) {
  out += "(time (now ";
  appendFixed(out, percept.serverTime_s);
  out += "))";
  if (percept.gameState) appendGameState(out, *percept.gameState);
  for (const auto& h : percept.heard) appendHear(out, h);
  if (percept.agentState) {
    const auto& a = *percept.agentState;
    out += "(AgentState (pan_tilt ";
    appendInt(out, a.pan_deg);
    out += ' ';
    appendInt(out, a.tilt_deg);
    out += ") (battery ";
    appendFixed(out, a.battery);
    out += ") (temp ";
    appendFixed(out, a.temperature);
    out += "))";
  }
  if (percept.vision) appendVision(out, *percept.vision);
}

std::string writePercept(const Percept& percept) {
  std::string out;
  appendPercept(out, percept);
  return out;
}

}  // namespace scorpius::protocol
