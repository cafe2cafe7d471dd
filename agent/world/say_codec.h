#pragma once
// The team's say messages: a compact encoding that fits the server's 20 characters of
// printable ASCII without space or parentheses (simspark-protocols.md §4.6). Positions are in
// the own-side frame, which all teammates share. Each field is fixed-width base-64:
//   header  kind(1) sender unum(1) observation cycle mod 4096 (2)
//   'B'     ball x y vx vy (8), sender x y (4), opponent unum the sender marks (1)  -> 17 chars
//   'O'     up to 3 x (opponent unum (1), x y (4))  [goalie alert, paper Fig. 2]   -> <= 19 chars
// Resolution: 7.8 mm in position over +-16 m, 9.8 mm/s in velocity over +-20 m/s.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace scorpius::agent {

inline constexpr std::size_t kMaxSayLength = 20;
inline constexpr double kCycle_s = 0.02;

struct HeardOpponent {
  int unum = 0;
  Eigen::Vector2d pos_m = Eigen::Vector2d::Zero();
};

struct SayMessage {
  enum class Kind : char { Ball = 'B', Opponents = 'O' };
  Kind kind = Kind::Ball;
  int sender = 0;           // unum 1..11
  double observed_s = 0.0;  // game time of the sender's observation
  Eigen::Vector2d ballPos_m = Eigen::Vector2d::Zero();
  Eigen::Vector2d ballVel_mps = Eigen::Vector2d::Zero();
  Eigen::Vector2d senderPos_m = Eigen::Vector2d::Zero();
  int marking = 0;                       // opponent unum the sender marks, 0 for none
  std::vector<HeardOpponent> opponents;  // at most 3
};

[[nodiscard]] std::string encodeSay(const SayMessage& m);

// Decodes a teammate's message heard at game time heard_s (which unwraps the cycle counter);
// nullopt for anything that is not one of ours (other teams' messages, garbage).
[[nodiscard]] std::optional<SayMessage> decodeSay(std::string_view text, double heard_s);

}  // namespace scorpius::agent
