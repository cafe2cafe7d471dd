#include "protocol/sexpr.h"

#include <limits>

namespace scorpius::protocol {

const SNode& SExpr::node() const {
  return tree_->nodes()[index_];
}
bool SExpr::isList() const {
  return valid() && node().isList;
}
std::string_view SExpr::atom() const {
  return valid() ? node().atom : std::string_view{};
}
std::size_t SExpr::size() const {
  return valid() ? node().childCount : 0;
}
std::size_t SExpr::offset() const {
  return valid() ? node().offset : 0;
}

SExpr SExpr::child(std::size_t i) const {
  if (!isList() || i >= node().childCount) return {};
  auto it = begin();
  for (std::size_t k = 0; k < i; ++k) ++it;
  return *it;
}

std::string_view SExpr::head() const {
  if (!isList() || node().childCount == 0) return {};
  const SNode& first = tree_->nodes()[index_ + 1];
  return first.isList ? std::string_view{} : first.atom;
}

SExpr SExpr::find(std::string_view name) const {
  for (SExpr c : *this) {
    if (c.head() == name) return c;
  }
  return {};
}

std::optional<double> SExpr::number(std::size_t i) const {
  const SExpr c = child(i);
  if (!c.isAtom()) return std::nullopt;
  return c.asDouble();
}

std::optional<std::int64_t> SExpr::integer(std::size_t i) const {
  const SExpr c = child(i);
  if (!c.isAtom()) return std::nullopt;
  return c.asInt();
}

SExpr::Iterator& SExpr::Iterator::operator++() {
  index_ = tree_->nodes()[index_].end;
  return *this;
}

SExpr::Iterator SExpr::begin() const {
  if (!isList()) return {tree_, 0};
  return {tree_, index_ + 1};
}

SExpr::Iterator SExpr::end() const {
  if (!isList()) return {tree_, 0};
  return {tree_, node().end};
}

Status parseSExprInto(std::string_view text, SExprTree& tree, const SExprOptions& options) {
  tree.nodes_.clear();
  tree.text_ = text;
  if (text.size() >= std::numeric_limits<std::uint32_t>::max()) {
    return makeError(options.source, 0, "input larger than 4 GiB");
  }
  // Root: a virtual list over the whole text. `parents` holds the open lists' node indices.
  tree.nodes_.push_back(SNode{{}, 0, 0, 0, true});
  std::vector<std::uint32_t> parents;
  parents.reserve(options.maxDepth + 1);
  parents.push_back(0);
  SExprReader reader(text, options.maxDepth);
  for (;;) {
    const auto token = reader.next();
    if (token == SExprReader::Token::Error) {
      const Error e = reader.error(options.source);
      tree.nodes_.clear();
      return e;
    }
    if (token == SExprReader::Token::End) break;
    if (token == SExprReader::Token::Close) {
      tree.nodes_[parents.back()].end = static_cast<std::uint32_t>(tree.nodes_.size());
      parents.pop_back();
      continue;
    }
    ++tree.nodes_[parents.back()].childCount;
    const auto index = static_cast<std::uint32_t>(tree.nodes_.size());
    const auto offset = static_cast<std::uint32_t>(reader.offset());
    if (token == SExprReader::Token::Open) {
      tree.nodes_.push_back(SNode{{}, offset, 0, 0, true});
      parents.push_back(index);
    } else {
      tree.nodes_.push_back(SNode{reader.atom(), offset, index + 1, 0, false});
    }
  }
  tree.nodes_[0].end = static_cast<std::uint32_t>(tree.nodes_.size());
  return Ok{};
}

Result<SExprTree> parseSExpr(std::string_view text, const SExprOptions& options) {
  SExprTree tree;
  Status s = parseSExprInto(text, tree, options);
  if (!s) return s.error();
  return tree;
}

}  // namespace scorpius::protocol
