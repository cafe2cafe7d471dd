// S-expression reader: the tree parser and the pull tokenizer must agree on every input, and
// the tokenizer's fast float path must give exactly the value the general parser gives.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "fuzz_check.h"
#include "protocol/sexpr.h"
#include "protocol/sexpr_number.h"
#include "protocol/sexpr_reader.h"

namespace {

using scorpius::fuzz::check;
using scorpius::protocol::SExprReader;
using Token = SExprReader::Token;

bool sameFloat(float a, float b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

// The short-number path of parseDouble (perceptor "%.2f" numbers) against the standard
// library's correctly rounded reading of the same atom, bit for bit.
void checkShortDouble(std::string_view atom) {
  double fast = 0;
  if (!scorpius::protocol::scanShortDouble(atom, fast)) return;
  double general = 0;
  const auto r = std::from_chars(atom.data(), atom.data() + atom.size(), general);
  check(r.ec == std::errc{} && r.ptr == atom.data() + atom.size(),
        "scanShortDouble accepted an atom from_chars refuses");
  check(std::memcmp(&fast, &general, sizeof fast) == 0, "scanShortDouble rounds differently");
}

// Walks the text twice, once through nextFloat and once through next + parseFloat.
bool walkTokens(std::string_view text, std::size_t maxDepth) {
  SExprReader fast(text, maxDepth);
  SExprReader slow(text, maxDepth);
  for (std::size_t steps = 0;; ++steps) {
    check(steps <= text.size() + 1, "the tokenizer did not advance");
    float value = 0;
    bool numeric = false;
    const Token a = fast.nextFloat(value, numeric);
    const Token b = slow.next();
    check(a == b, "nextFloat and next disagree on a token");
    if (a == Token::Atom) {
      check(fast.atom() == slow.atom(), "nextFloat and next disagree on an atom");
      const auto v = scorpius::protocol::parseFloat(slow.atom());
      check(numeric == v.has_value(), "the fast float path disagrees on what is a number");
      if (numeric) check(sameFloat(value, *v), "the fast float path rounds differently");
      checkShortDouble(slow.atom());
    }
    if (a == Token::Error) {
      scorpius::fuzz::checkOneLine(fast.error("fuzz").message);
      return false;
    }
    if (a == Token::End) return true;
  }
}

void walkTree(scorpius::protocol::SExpr e, std::size_t& visited) {
  ++visited;
  (void)e.atom();
  (void)e.head();
  (void)e.find("pos");
  (void)e.number(1);
  (void)e.integer(1);
  check(!e.child(e.size()).valid(), "a child past the end is valid");
  for (scorpius::protocol::SExpr c : e) walkTree(c, visited);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  constexpr std::size_t kDepth = 16;  // small, so the depth limit is reached often
  const bool tokensOk = walkTokens(text, kDepth);
  auto tree = scorpius::protocol::parseSExpr(text, {"fuzz", kDepth});
  check(tokensOk == static_cast<bool>(tree), "the tree parser and the tokenizer disagree");
  if (!tree) {
    scorpius::fuzz::checkOneLine(tree.error().message);
    return 0;
  }
  std::size_t visited = 0;
  walkTree(tree->root(), visited);
  check(visited == tree->nodes().size(), "walking the tree misses or repeats nodes");
  return 0;
}
