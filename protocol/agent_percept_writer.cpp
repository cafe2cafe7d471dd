// appendPercept: the server-side writer of perceptor messages (agent_perceptors.h). The layout
// copies rcssserver3d 0.7.3 byte for byte (fixtures/rcssserver3d-sphereagent-sample.txt).

#include <charconv>
#include <string_view>

#include "protocol/agent_perceptors.h"
#include "protocol/fixed_number.h"

namespace scorpius::protocol {
namespace {

void appendFixed(std::string& out, double v) {
  char buf[kFixedMax];
  out.append(buf, writeFixed(buf, v));
}

// Integers as std::to_string writes them, without a temporary string.
void appendInt(std::string& out, int v) {
  char buf[16];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void appendPolar(std::string& out, const Polar& p) {
  char buf[3 * kFixedMax + 8];
  char* at = buf;
  for (char c : std::string_view("(pol ")) *at++ = c;
  at = writeFixed(at, p.dist_m);
  *at++ = ' ';
  at = writeFixed(at, p.horizontal_deg);
  *at++ = ' ';
  at = writeFixed(at, p.vertical_deg);
  *at++ = ')';
  out.append(buf, at);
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
