#pragma once
// S-expressions over a byte buffer, zero-copy: SExprTree parses a whole text into a flat node
// array (one allocation, reusable across messages) and SExpr is a cheap view into it. Atoms
// are std::string_views into the caller's buffer, which must outlive the tree.
//
//   auto tree = parseSExpr("(time (now 5.24))(GS (sl 0))", {"agent message 3"});
//   for (SExpr e : tree->root()) if (e.head() == "time") now = e.find("now").number(1);

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <optional>
#include <string_view>
#include <vector>

#include "protocol/sexpr_number.h"
#include "protocol/sexpr_reader.h"
#include "soccer/result.h"

namespace scorpius::protocol {

struct SExprOptions {
  std::string_view source = "s-expression";  // names the input in error messages
  std::size_t maxDepth = kDefaultMaxDepth;
};

// One token of the tree: a list or an atom. Nodes are stored in document order, so a list's
// children follow it and its subtree ends at `end`.
struct SNode {
  std::string_view atom;     // atom text; empty for lists
  std::uint32_t offset = 0;  // byte offset of the atom or of the '('
  std::uint32_t end = 0;     // index one past the last node of this subtree
  std::uint32_t childCount = 0;
  bool isList = false;
};

class SExprTree;

class SExpr {
 public:
  SExpr() = default;
  SExpr(const SExprTree* tree, std::uint32_t index) : tree_(tree), index_(index) {}

  [[nodiscard]] bool valid() const { return tree_ != nullptr; }
  [[nodiscard]] bool isList() const;
  [[nodiscard]] bool isAtom() const { return valid() && !isList(); }
  [[nodiscard]] std::string_view atom() const;     // empty unless an atom
  [[nodiscard]] std::size_t size() const;          // number of children of a list
  [[nodiscard]] std::size_t offset() const;        // byte offset in the parsed text
  [[nodiscard]] SExpr child(std::size_t i) const;  // invalid SExpr when out of range
  // The first child's atom text when this is a list that starts with an atom, else "".
  [[nodiscard]] std::string_view head() const;
  // The first child list whose head is `name` (e.g. find("pos") in "(P (pos 1 2 3))").
  [[nodiscard]] SExpr find(std::string_view name) const;
  // Child i parsed as a number; nullopt when missing or not numeric. NaN/inf pass through.
  [[nodiscard]] std::optional<double> number(std::size_t i) const;
  [[nodiscard]] std::optional<std::int64_t> integer(std::size_t i) const;
  // This atom as a number.
  [[nodiscard]] std::optional<double> asDouble() const { return parseDouble(atom()); }
  [[nodiscard]] std::optional<std::int64_t> asInt() const { return parseInt(atom()); }

  class Iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = SExpr;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = SExpr;
    Iterator() = default;
    Iterator(const SExprTree* tree, std::uint32_t index) : tree_(tree), index_(index) {}
    SExpr operator*() const { return {tree_, index_}; }
    Iterator& operator++();
    Iterator operator++(int) {
      Iterator old = *this;
      ++*this;
      return old;
    }
    friend bool operator==(const Iterator& a, const Iterator& b) { return a.index_ == b.index_; }

   private:
    const SExprTree* tree_ = nullptr;
    std::uint32_t index_ = 0;
  };
  [[nodiscard]] Iterator begin() const;
  [[nodiscard]] Iterator end() const;

 private:
  [[nodiscard]] const SNode& node() const;
  const SExprTree* tree_ = nullptr;
  std::uint32_t index_ = 0;
};

class SExprTree {
 public:
  // The virtual list of every top-level expression in the text.
  [[nodiscard]] SExpr root() const { return {this, 0}; }
  [[nodiscard]] std::string_view text() const { return text_; }
  [[nodiscard]] const std::vector<SNode>& nodes() const { return nodes_; }

 private:
  friend Status parseSExprInto(std::string_view, SExprTree&, const SExprOptions&);
  std::vector<SNode> nodes_;
  std::string_view text_;
};

// Parses text into tree, reusing its storage. On error the tree is left empty.
Status parseSExprInto(std::string_view text, SExprTree& tree, const SExprOptions& options = {});
Result<SExprTree> parseSExpr(std::string_view text, const SExprOptions& options = {});

}  // namespace scorpius::protocol
