#pragma once
// Recognition of the ball, Nao robots and sphere agents in a monitor scene graph
// (simspark-protocols.md section 3.7). No node carries an object name, so everything goes by
// mesh and material names:
//   ball   - the top-level TRF whose child mesh loads models/soccerball.obj;
//   robot  - a top-level TRF container whose first child (the torso TRF) holds a
//            models/naobody<t>.obj mesh with materials matNum<unum>, matLeft|matRight,
//            matType<t> (before init just matNum/matTeam: side Unknown, unum 0);
//   sphere - a top-level container whose first child holds a StdUnitSphere mesh; its side and
//            number come from matLeft|matRight and matNum<n> when present (our embedded
//            server writes them; a stock server's spheres carry none).
// Deltas change only poses and visibility, so the classification is done once per full scene
// and each frame only reads poses.

#include <cstdint>
#include <string_view>
#include <vector>

#include "protocol/scene_graph.h"
#include "soccer/frame.h"

namespace scorpius::protocol {

PartShape partShapeFromMesh(std::string_view mesh);

class SceneObjects {
 public:
  // Fills frame.ball and frame.players from the scene, reusing the vectors and strings already
  // in `frame` so a steady stream of frames does not allocate. Leaves the other fields alone.
  void extract(SceneGraph& scene, Frame& frame);
  // Robots (Naos and spheres) in the scene, classifying it first when it changed.
  std::size_t bodyCount(const SceneGraph& scene);

 private:
  struct PartRef {
    std::uint32_t mesh = 0;  // the mesh node; its world pose is its parent TRF's
    PartShape shape = PartShape::Other;
  };
  struct Body {
    std::uint32_t torso = 0;  // the first child TRF: the player's pose
    BodyKind kind = BodyKind::Nao;
    PlayerId id;
    int robotType = 0;
    double radius_m = 0.22;
    std::vector<PartRef> parts;  // every mesh of the container (Nao only)
  };
  void classify(const SceneGraph& scene);

  std::uint64_t generation_ = ~std::uint64_t{0};
  std::uint32_t ball_ = kNoParent;
  std::vector<Body> bodies_;
};

}  // namespace scorpius::protocol
