#pragma once
// The monitor scene graph, kept across messages: built from an RSG (full scene) and updated
// in place by RDS deltas, which have exactly the tree shape of the last full scene and are
// matched by position (simspark-protocols.md sections 3.3-3.5). Nodes are stored flat in
// depth-first order, so a delta is applied in one pass with a running node index; strings
// live in one pool, so rebuilding a scene reuses the storage of the last one.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "protocol/sexpr_reader.h"
#include "soccer/result.h"

namespace scorpius::protocol {

enum class SceneNodeKind : std::uint8_t {
  Transform,           // TRF: local 4x4 matrix
  StaticMesh,          // StaticMesh: model or primitive, materials via resetMaterials
  SingleMaterialMesh,  // SMN: one material via sMat
  Light,
  Group,    // "nd" without a type token
  Unknown,  // a type token we do not know (kept so the shape still matches)
};

inline constexpr std::uint32_t kNoParent = 0xffffffffu;
// A full 11 v 11 Nao scene has about 1,200 nodes (61 for the field, 51 per robot); the cap keeps
// a hostile "(nd)(nd)..." message of 64 MiB from becoming gigabytes of nodes.
inline constexpr std::size_t kDefaultMaxSceneNodes = 16384;

struct TextRef {  // a string in SceneGraph's pool
  std::uint32_t offset = 0;
  std::uint32_t length = 0;
};

struct SceneNode {
  SceneNodeKind kind = SceneNodeKind::Group;
  std::uint32_t parent = kNoParent;
  std::uint32_t end = 0;  // index one past this node's subtree
  std::uint32_t childCount = 0;
  // Transform: column-major, El(row, col) = slt[col * 4 + row]; translation in slt[12..14].
  std::array<float, 16> slt{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  // Meshes.
  bool visible = true;
  bool transparent = false;
  TextRef mesh;        // "models/naobody0.obj", "StdUnitSphere", ...
  TextRef loadParams;  // the atoms after the mesh name, space separated ("0.015 0.08")
  std::array<float, 3> scale{1, 1, 1};  // sSc
  std::uint32_t firstMaterial = 0;      // into SceneGraph::materialRefs()
  std::uint32_t materialCount = 0;
  // Light colours, RGBA.
  std::array<float, 4> diffuse{};
  std::array<float, 4> ambient{};
  std::array<float, 4> specular{};
};

class SceneGraph {
 public:
  // Reads a node list "((nd ...)(nd ...))" from r (positioned before its '(') as a new scene.
  // `source` names the message in errors. On error the graph is left invalid.
  Status readFull(SExprReader& r, std::string_view source);
  // Applies a delta node list to the current scene. A shape mismatch, a bad value or a
  // syntax error leaves the graph invalid: wait for the next full scene.
  Status applyDelta(SExprReader& r, std::string_view source);

  [[nodiscard]] bool valid() const { return valid_; }
  void clear();
  // A full scene with more nodes than this fails ("scene has more than N nodes").
  void setMaxNodes(std::size_t maxNodes) { maxNodes_ = maxNodes; }
  [[nodiscard]] std::size_t maxNodes() const { return maxNodes_; }

  [[nodiscard]] const std::vector<SceneNode>& nodes() const { return nodes_; }
  [[nodiscard]] std::string_view text(TextRef ref) const {
    return std::string_view(pool_).substr(ref.offset, ref.length);
  }
  [[nodiscard]] std::string_view material(const SceneNode& n, std::uint32_t i) const {
    return text(materials_[n.firstMaterial + i]);
  }
  [[nodiscard]] bool hasMaterial(const SceneNode& n, std::string_view name) const;
  // Indices of the top-level nodes (the children of the scene root), in order.
  [[nodiscard]] std::vector<std::uint32_t> topLevel() const;
  [[nodiscard]] std::size_t topLevelCount() const { return topLevelCount_; }
  // Every node's world pose: parents' SLTs multiplied down the tree (a non-Transform node
  // has its parent's pose). Recomputes only subtrees whose SLT changed since the last call.
  const std::vector<Eigen::Isometry3d>& worldPoses();

  // Changes whenever a full scene is read or the graph is cleared: what a delta cannot change
  // (shape, meshes, materials) stays the same while this does.
  [[nodiscard]] std::uint64_t generation() const { return generation_; }

  // Property lists that were skipped because we do not know them (counted, not fatal).
  [[nodiscard]] std::uint64_t unknownItems() const { return unknownItems_; }

 private:
  friend class SceneReader;
  std::vector<SceneNode> nodes_;
  std::vector<TextRef> materials_;
  std::string pool_;
  std::size_t topLevelCount_ = 0;
  std::size_t maxNodes_ = kDefaultMaxSceneNodes;
  bool valid_ = false;
  std::uint64_t generation_ = 0;
  std::uint64_t unknownItems_ = 0;
  std::vector<Eigen::Isometry3d> world_;
  std::vector<std::uint8_t> dirty_;  // SLT changed since the last worldPoses()
  bool allDirty_ = true;
};

}  // namespace scorpius::protocol
