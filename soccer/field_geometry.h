#pragma once
// Field geometry of rcssserver3d 0.7.x. Defaults are the server's environment predicates
// (simspark-protocols.md sections 3.6 and 7.1); monitors overwrite them from each full state.

namespace scorpius {

struct FieldGeometry {
  double length_m = 30.0;             // FieldLength: x in [-length/2, length/2]
  double width_m = 20.0;              // FieldWidth: y in [-width/2, width/2]
  double height_m = 40.0;             // FieldHeight
  double goalWidth_m = 2.1;           // GoalWidth: posts at y = +-goalWidth/2
  double goalDepth_m = 0.6;           // GoalDepth
  double goalHeight_m = 0.8;          // GoalHeight
  double borderSize_m = 0.0;          // BorderSize
  double penaltyLength_m = 1.8;       // not sent to monitors; soccerruleaspect.cpp
  double penaltyWidth_m = 6.0;        // PenaltyWidth 3.9 + GoalWidth 2.1
  double centreCircleRadius_m = 2.0;  // FreeKickDistance
  double freeKickDistance_m = 2.0;    // FreeKickDistance
  double ballRadius_m = 0.042;        // BallRadius
  double ballMass_kg = 0.026;         // BallMass
  double agentRadius_m = 0.4;         // AgentRadius (the server's predicate, not the sphere's)
  double lineWidth_m = 0.05;          // painted line width of naosoccerfield.obj's texture

  [[nodiscard]] double halfLength() const { return length_m / 2.0; }
  [[nodiscard]] double halfWidth() const { return width_m / 2.0; }
};

}  // namespace scorpius
