#include "protocol/scene_graph.h"

#include <algorithm>
#include <cmath>

#include "protocol/sexpr_number.h"

namespace scorpius::protocol {
namespace {

using Token = SExprReader::Token;

SceneNodeKind kindFromToken(std::string_view t) {
  if (t == "TRF") return SceneNodeKind::Transform;
  if (t == "StaticMesh") return SceneNodeKind::StaticMesh;
  if (t == "SMN") return SceneNodeKind::SingleMaterialMesh;
  if (t == "Light") return SceneNodeKind::Light;
  return SceneNodeKind::Unknown;
}

std::string_view kindToken(SceneNodeKind k) {
  switch (k) {
    case SceneNodeKind::Transform:
      return "TRF";
    case SceneNodeKind::StaticMesh:
      return "StaticMesh";
    case SceneNodeKind::SingleMaterialMesh:
      return "SMN";
    case SceneNodeKind::Light:
      return "Light";
    case SceneNodeKind::Group:
      return "untyped nd";
    case SceneNodeKind::Unknown:
      break;
  }
  return "unknown";
}

}  // namespace

// One pass over a node list, building (full) or updating (delta) the graph. Errors are put on
// the reader so they carry the offset of the token at fault.
class SceneReader {
 public:
  SceneReader(SceneGraph& g, SExprReader& r, bool full) : g_(g), r_(r), full_(full) {}

  bool run() {
    if (r_.next() != Token::Open) return failExpected("'(' to start the node list");
    for (;;) {
      const Token t = r_.next();
      if (t == Token::Close) break;
      if (t != Token::Open || !expectNd()) return failExpected("'(nd' in the node list");
      ++topLevel_;
      if (!(full_ ? readFullNode(kNoParent) : readDeltaNode(kNoParent))) return false;
    }
    if (full_) {
      g_.topLevelCount_ = topLevel_;
    } else if (cursor_ != g_.nodes_.size()) {
      return fail("delta ends after " + std::to_string(topLevel_) +
                  " top-level nodes, the full scene has " + std::to_string(g_.topLevelCount_));
    }
    return true;
  }

 private:
  bool fail(std::string what) {
    if (r_.problem().empty()) r_.fail(std::move(what));
    return false;
  }
  // Keeps a tokenizer error (bad byte, truncation) rather than masking it.
  bool failExpected(std::string_view what) {
    if (r_.problem().empty()) {
      r_.fail("expected " + std::string(what) + ", found " + describeToken());
    }
    return false;
  }
  std::string describeToken() const {
    const std::string_view t = r_.text();
    if (r_.offset() >= t.size()) return "end of message";
    if (t[r_.offset()] == '(' || t[r_.offset()] == ')')
      return std::string("'") + t[r_.offset()] + "'";
    return "'" + std::string(r_.atom()) + "'";
  }
  bool expectNd() { return r_.next() == Token::Atom && r_.atom() == "nd"; }

  bool readFullNode(std::uint32_t parent) {
    if (g_.nodes_.size() >= g_.maxNodes_) {
      return fail("scene has more than " + std::to_string(g_.maxNodes_) + " nodes (the limit)");
    }
    const auto index = static_cast<std::uint32_t>(g_.nodes_.size());
    g_.nodes_.emplace_back();
    g_.nodes_[index].parent = parent;
    Token t = r_.next();
    if (t == Token::Atom) {
      g_.nodes_[index].kind = kindFromToken(r_.atom());
      if (g_.nodes_[index].kind == SceneNodeKind::Unknown) ++g_.unknownItems_;
      t = r_.next();
    }
    if (!readBody(index, t)) return false;
    g_.nodes_[index].end = static_cast<std::uint32_t>(g_.nodes_.size());
    return true;
  }

  bool readDeltaNode(std::uint32_t parent) {
    const std::uint32_t index = cursor_;
    if (index >= g_.nodes_.size() || g_.nodes_[index].parent != parent) {
      return fail(parent == kNoParent
                      ? "delta has more top-level nodes than the full scene (" +
                            std::to_string(g_.topLevelCount_) + ")"
                      : "delta gives node " + std::to_string(parent) + " more children than the " +
                            std::to_string(g_.nodes_[parent].childCount) + " of the full scene");
    }
    ++cursor_;
    Token t = r_.next();
    if (t == Token::Atom) {
      const SceneNodeKind k = kindFromToken(r_.atom());
      if (k != g_.nodes_[index].kind) {
        return fail("delta calls node " + std::to_string(index) + " '" + std::string(r_.atom()) +
                    "', the full scene has " + std::string(kindToken(g_.nodes_[index].kind)));
      }
      t = r_.next();
    }
    if (!readBody(index, t)) return false;
    if (cursor_ != g_.nodes_[index].end) {
      return fail("delta gives node " + std::to_string(index) + " fewer children than the " +
                  std::to_string(g_.nodes_[index].childCount) + " of the full scene");
    }
    return true;
  }

  // Properties and children up to the node's ')'; t is the first token after the type.
  bool readBody(std::uint32_t index, Token t) {
    for (;; t = r_.next()) {
      if (t == Token::Close) return true;
      if (t != Token::Open) return failExpected("'(' or ')' in an nd node");
      if (r_.next() != Token::Atom) return failExpected("a property name or 'nd'");
      const std::string_view head = r_.atom();
      if (head == "nd") {
        if (full_) ++g_.nodes_[index].childCount;
        if (!(full_ ? readFullNode(index) : readDeltaNode(index))) return false;
      } else if (!readProperty(index, head)) {
        return false;
      }
    }
  }

  bool readProperty(std::uint32_t index, std::string_view head) {
    SceneNode& n = g_.nodes_[index];
    if (head == "SLT") {
      if (n.kind != SceneNodeKind::Transform) {
        return fail("SLT on node " + std::to_string(index) + ", a " +
                    std::string(kindToken(n.kind)));
      }
      if (!readFloats(n.slt.data(), 16, "SLT")) return false;
      if (!full_) g_.dirty_[index] = 1;  // a full scene recomputes every pose anyway
      return true;
    }
    if (head == "setVisible") return readVisible(n);
    if (head == "sSc") return readFloats(n.scale.data(), 3, "sSc");
    if (head == "load") return readLoad(n);
    if (head == "resetMaterials" || head == "sMat") return readMaterials(n);
    if (head == "setTransparent") {
      n.transparent = true;
      return r_.next() == Token::Close || failExpected("')' after setTransparent");
    }
    if (head == "setDiffuse") return readFloats(n.diffuse.data(), 4, "setDiffuse");
    if (head == "setAmbient") return readFloats(n.ambient.data(), 4, "setAmbient");
    if (head == "setSpecular") return readFloats(n.specular.data(), 4, "setSpecular");
    ++g_.unknownItems_;
    return r_.skipToDepth(r_.depth() - 1);
  }

  bool readFloats(float* out, int count, std::string_view what) {
    for (int k = 0; k < count; ++k) {
      bool numeric = false;
      const Token t = r_.nextFloat(out[k], numeric);
      if (t != Token::Atom) {
        return failExpected(std::to_string(count) + " numbers in " + std::string(what) + " (got " +
                            std::to_string(k) + ")");
      }
      if (!numeric) return failExpected("a number in " + std::string(what));
      if (!std::isfinite(out[k])) {
        r_.fail("non-finite value '" + std::string(r_.atom()) + "' in " + std::string(what));
        return false;
      }
    }
    if (r_.next() != Token::Close) {
      return failExpected("')' after " + std::to_string(count) + " numbers in " +
                          std::string(what));
    }
    return true;
  }

  bool readVisible(SceneNode& n) {
    if (r_.next() != Token::Atom) return failExpected("0 or 1 in setVisible");
    const auto v = parseInt(r_.atom());
    if (!v || (*v != 0 && *v != 1)) return failExpected("0 or 1 in setVisible");
    n.visible = *v == 1;
    return r_.next() == Token::Close || failExpected("')' after setVisible");
  }

  TextRef store(std::string_view s) {
    TextRef ref{static_cast<std::uint32_t>(g_.pool_.size()), static_cast<std::uint32_t>(s.size())};
    g_.pool_.append(s);
    return ref;
  }

  bool readLoad(SceneNode& n) {
    if (r_.next() != Token::Atom) return failExpected("a mesh name in load");
    n.mesh = store(r_.atom());
    n.loadParams = TextRef{static_cast<std::uint32_t>(g_.pool_.size()), 0};
    for (Token t = r_.next();; t = r_.next()) {
      if (t == Token::Close) break;
      if (t != Token::Atom) return failExpected("mesh parameters in load");
      if (n.loadParams.length > 0) g_.pool_.push_back(' ');
      g_.pool_.append(r_.atom());
      n.loadParams.length = static_cast<std::uint32_t>(g_.pool_.size() - n.loadParams.offset);
    }
    return true;
  }

  bool readMaterials(SceneNode& n) {
    n.firstMaterial = static_cast<std::uint32_t>(g_.materials_.size());
    n.materialCount = 0;
    for (Token t = r_.next();; t = r_.next()) {
      if (t == Token::Close) return true;
      if (t != Token::Atom) return failExpected("material names");
      g_.materials_.push_back(store(r_.atom()));
      ++n.materialCount;
    }
  }

  SceneGraph& g_;
  SExprReader& r_;
  bool full_;
  std::uint32_t cursor_ = 0;  // delta: index of the next node to match
  std::size_t topLevel_ = 0;
};

Status SceneGraph::readFull(SExprReader& r, std::string_view source) {
  clear();
  SceneReader reader(*this, r, true);
  if (!reader.run()) {
    clear();
    return r.error(source);
  }
  dirty_.assign(nodes_.size() + 1, 1);
  allDirty_ = true;
  valid_ = true;
  ++generation_;
  return Ok{};
}

Status SceneGraph::applyDelta(SExprReader& r, std::string_view source) {
  if (!valid_) return makeError(source, r.offset(), "delta without a preceding full scene");
  SceneReader reader(*this, r, false);
  if (!reader.run()) {
    valid_ = false;
    return r.error(source);
  }
  return Ok{};
}

void SceneGraph::clear() {
  nodes_.clear();
  materials_.clear();
  pool_.clear();
  topLevelCount_ = 0;
  valid_ = false;
  allDirty_ = true;
  ++generation_;
}

bool SceneGraph::hasMaterial(const SceneNode& n, std::string_view name) const {
  for (std::uint32_t i = 0; i < n.materialCount; ++i) {
    if (material(n, i) == name) return true;
  }
  return false;
}

std::vector<std::uint32_t> SceneGraph::topLevel() const {
  std::vector<std::uint32_t> out;
  out.reserve(topLevelCount_);
  for (std::uint32_t i = 0; i < nodes_.size(); i = nodes_[i].end) out.push_back(i);
  return out;
}

const std::vector<Eigen::Isometry3d>& SceneGraph::worldPoses() {
  world_.resize(nodes_.size(), Eigen::Isometry3d::Identity());
  dirty_.resize(nodes_.size() + 1, 1);
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const SceneNode& n = nodes_[i];
    const bool parentDirty = n.parent != kNoParent && dirty_[n.parent] != 0;
    if (!allDirty_ && dirty_[i] == 0 && !parentDirty) continue;
    dirty_[i] = 1;  // so its children are recomputed too
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    if (n.kind == SceneNodeKind::Transform) {
      local.matrix() = Eigen::Map<const Eigen::Matrix4f>(n.slt.data()).cast<double>();
    }
    world_[i] = n.parent == kNoParent ? local : world_[n.parent] * local;
  }
  std::fill(dirty_.begin(), dirty_.end(), std::uint8_t{0});
  allDirty_ = false;
  return world_;
}

}  // namespace scorpius::protocol
