#include "protocol/sexpr.h"

#include <algorithm>
#include <array>
#include <limits>

namespace scorpius::protocol {
namespace {

// The stack of open lists: on the stack when the depth limit allows at most 128 open lists (the
// reader fails before a list deeper than the limit is opened), in a vector otherwise.
class OpenLists {
 public:
  explicit OpenLists(std::size_t capacity) : onHeap_(capacity == 0 || capacity > kInline) {
    if (onHeap_) heap_.reserve(std::min<std::size_t>(capacity, 1024));
  }
  void push_back(std::uint32_t i) {
    if (onHeap_) {
      heap_.push_back(i);
    } else {
      inline_[size_++] = i;
    }
  }
  void pop_back() { onHeap_ ? heap_.pop_back() : void(--size_); }
  [[nodiscard]] std::uint32_t back() const { return onHeap_ ? heap_.back() : inline_[size_ - 1]; }

 private:
  static constexpr std::size_t kInline = 128;
  bool onHeap_;
  std::array<std::uint32_t, kInline> inline_{};
  std::size_t size_ = 0;
  std::vector<std::uint32_t> heap_;
};

}  // namespace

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
  // Every node takes at least two bytes ("a " or "()"), so a quarter of the text is a good
  // first capacity: one allocation instead of a dozen doublings for a fresh tree.
  tree.nodes_.reserve(text.size() / 4 + 2);
  // Root: a virtual list over the whole text. `parents` holds the open lists' node indices;
  // messages nest a few levels, so the usual depth limits fit a stack buffer.
  tree.nodes_.push_back(SNode{{}, 0, 0, 0, true});
  OpenLists parents(options.maxDepth + 1);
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
