#pragma once
// Perceptor messages of rcssserver3d as a sphere agent (and a Nao) receives them
// (simspark-protocols.md sections 4.3, 4.4, 4.6 and 5.3). The agent reads them with
// parsePercept; the embedded server writes them with appendPercept, its exact inverse: for every
// sphere-agent fixture message, appendPercept(parsePercept(m)) == m. Angles are degrees (wire).

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "soccer/play_mode.h"
#include "soccer/result.h"
#include "soccer/side.h"

namespace scorpius::protocol {

struct Polar {  // (pol d h v): camera-relative; h positive to the left, v positive up
  double dist_m = 0, horizontal_deg = 0, vertical_deg = 0;
  friend bool operator==(const Polar&, const Polar&) = default;
};

struct SeenLandmark {  // (F1L (pol ...)), (G2R (pol ...)); also B for the ball
  std::string name;
  Polar pol;
  friend bool operator==(const SeenLandmark&, const SeenLandmark&) = default;
};

struct SeenPart {  // one body part of a Nao, e.g. (head (pol ...)); name empty for a sphere
  std::string name;
  Polar pol;
  friend bool operator==(const SeenPart&, const SeenPart&) = default;
};

struct SeenPlayer {  // (P (team X) (id n) (pol ...)) for a sphere, (P ... (head (pol ...)) ...)
  std::string team;
  int id = 0;
  std::vector<SeenPart> parts;
  friend bool operator==(const SeenPlayer&, const SeenPlayer&) = default;
};

struct SeenLine {  // (L (pol ...) (pol ...))
  Polar a, b;
  friend bool operator==(const SeenLine&, const SeenLine&) = default;
};

struct Vision {  // (See ...): written in the order landmarks, ball, players, lines, mypos
  std::vector<SeenLandmark> landmarks;  // flags and goal posts in message order
  std::optional<Polar> ball;
  std::vector<SeenPlayer> players;
  std::vector<SeenLine> lines;
  std::optional<std::array<double, 3>> myPos_m;  // (mypos x y z), own-side frame
};

struct GameStatePercept {  // (GS [(unum n) (team left|right)] (sl a) (sr b) (t s) (pm Name))
  std::optional<int> unum;
  Side team = Side::Unknown;  // only with unum, in the first GS after init
  int scoreLeft = 0, scoreRight = 0;
  double gameTime_s = 0;
  PlayMode playMode = PlayMode::BeforeKickOff;
};

struct HeardMessage {  // (hear team time self|dirDeg msg)
  std::string team;    // LabelMessages: the speaker's team name
  double gameTime_s = 0;
  bool self = false;
  double direction_deg = 0;  // when not self
  std::string message;
};

struct AgentStatePercept {        // (AgentState (pan_tilt p t) (battery b) (temp c))
  int pan_deg = 0, tilt_deg = 0;  // rounded on the wire
  double battery = 100, temperature = 23;
};

struct Percept {
  double serverTime_s = 0;  // (time (now t))
  std::optional<GameStatePercept> gameState;
  std::vector<HeardMessage> heard;
  std::optional<AgentStatePercept> agentState;
  std::optional<Vision> vision;
  int otherPerceptors = 0;  // perceptors of other bodies (GYR, ACC, HJ, FRP ...): skipped
};

// Reads one perceptor message; errors name the source and the byte offset. The layouts servers
// write are read while tokenizing; any other form goes to parsePerceptGeneral, so the result
// (or the error) is always parsePerceptGeneral's.
Result<Percept> parsePercept(std::string_view message,
                             std::string_view source = "perceptor message");
// The general reader alone: parses the whole message into an SExprTree, then reads it (every
// argument order, extra fields ignored as the grammar allows).
Result<Percept> parsePerceptGeneral(std::string_view message,
                                    std::string_view source = "perceptor message");
// The fast path alone: true when the message is in a server's own layout (each entry in its one
// exact form) and was read into `out` while tokenizing; false for any other input, with `out`
// unspecified. Where true, `out` equals parsePerceptGeneral's result.
[[nodiscard]] bool readServerLayout(std::string_view message, Percept& out);

// Appends the message in the server's text format: "%.2f" numbers, integer scores and
// pan/tilt, no separators between perceptors and one space inside them.
void appendPercept(std::string& out, const Percept& percept);
std::string writePercept(const Percept& percept);

}  // namespace scorpius::protocol
