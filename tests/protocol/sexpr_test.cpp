// The S-expression tree, pull reader and writer: structure, zero-copy atoms, error offsets.
#include "protocol/sexpr.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "protocol/sexpr_writer.h"

namespace scorpius::protocol {
namespace {

TEST(SExprTree, ParsesNestedListsWithOptionalWhitespace) {
  const std::string text = "((time 0))(RDS 0 1)((nd(nd StaticMesh))(nd (SLT 1 0 -0)))";
  auto tree = parseSExpr(text);
  ASSERT_TRUE(tree.ok()) << tree.error().message;
  const SExpr root = tree->root();
  ASSERT_EQ(root.size(), 3u);
  EXPECT_EQ(root.child(0).child(0).head(), "time");
  EXPECT_EQ(root.child(1).head(), "RDS");
  EXPECT_EQ(*root.child(1).integer(2), 1);
  const SExpr nodes = root.child(2);
  ASSERT_EQ(nodes.size(), 2u);
  EXPECT_EQ(nodes.child(0).child(1).child(1).atom(), "StaticMesh");
  const SExpr slt = nodes.child(1).find("SLT");
  ASSERT_TRUE(slt.valid());
  EXPECT_EQ(slt.size(), 4u);
  EXPECT_TRUE(std::signbit(*slt.number(3)));
  EXPECT_EQ(slt.offset(), text.find("(SLT"));
}

TEST(SExprTree, AtomsAreViewsIntoTheBuffer) {
  const std::string text = "(init (unum 1)(teamname LeftTeam))";
  auto tree = parseSExpr(text);
  ASSERT_TRUE(tree.ok());
  const std::string_view name = tree->root().child(0).find("teamname").child(1).atom();
  EXPECT_EQ(name, "LeftTeam");
  EXPECT_GE(name.data(), text.data());
  EXPECT_LT(name.data(), text.data() + text.size());
}

TEST(SExprTree, IteratesChildrenAndSkipsSubtrees) {
  auto tree = parseSExpr("(a (b (c d) e) f (g))");
  ASSERT_TRUE(tree.ok());
  std::string heads;
  for (SExpr c : tree->root().child(0)) heads += c.isAtom() ? std::string(c.atom()) : "L";
  EXPECT_EQ(heads, "aLfL");
  EXPECT_FALSE(tree->root().child(0).child(9).valid());
  EXPECT_EQ(tree->root().child(0).child(2).head(), "");
}

TEST(SExprTree, ReportsUnclosedListWithOffsets) {
  auto tree = parseSExpr("(a (b c)", {"monitor message 7"});
  ASSERT_FALSE(tree.ok());
  EXPECT_EQ(tree.error().message,
            "monitor message 7: byte 8: expected ')' to close '(' at byte 0, found end of input");
}

TEST(SExprTree, ReportsStrayCloseAndBadBytes) {
  auto stray = parseSExpr("(a))");
  ASSERT_FALSE(stray.ok());
  EXPECT_EQ(stray.error().message, "s-expression: byte 3: unexpected ')' with no open list");
  auto junk = parseSExpr(std::string("(a \x01\xff)", 6));
  ASSERT_FALSE(junk.ok());
  EXPECT_EQ(junk.error().message, "s-expression: byte 3: unexpected byte 0x01");
  auto nul = parseSExpr(std::string("(a\0)", 4));
  ASSERT_FALSE(nul.ok());
  EXPECT_NE(nul.error().message.find("byte 2"), std::string::npos);
}

TEST(SExprTree, EnforcesTheDepthCap) {
  const std::string deep64 = std::string(64, '(') + std::string(64, ')');
  EXPECT_TRUE(parseSExpr(deep64).ok());
  const std::string deep65 = std::string(65, '(') + std::string(65, ')');
  auto tree = parseSExpr(deep65);
  ASSERT_FALSE(tree.ok());
  EXPECT_EQ(tree.error().message, "s-expression: byte 64: nesting deeper than 64 levels");
  EXPECT_TRUE(parseSExpr(deep65, {"x", 100}).ok());
  // A million '(' must fail fast and not overflow any stack.
  EXPECT_FALSE(parseSExpr(std::string(1'000'000, '(')).ok());
}

TEST(SExprTree, ReusesStorageAcrossParses) {
  SExprTree tree;
  ASSERT_TRUE(parseSExprInto("(a b c)(d)", tree).ok());
  EXPECT_EQ(tree.root().size(), 2u);
  ASSERT_FALSE(parseSExprInto("(a", tree).ok());
  EXPECT_TRUE(tree.nodes().empty());
  ASSERT_TRUE(parseSExprInto("", tree).ok());
  EXPECT_EQ(tree.root().size(), 0u);
}

TEST(SExprReader, PullsTokensWithOffsetsAndDepth) {
  SExprReader r("(nd (SLT 1 2))");
  using T = SExprReader::Token;
  EXPECT_EQ(r.next(), T::Open);
  EXPECT_EQ(r.next(), T::Atom);
  EXPECT_EQ(r.atom(), "nd");
  EXPECT_EQ(r.next(), T::Open);
  EXPECT_EQ(r.offset(), 4u);
  EXPECT_EQ(r.depth(), 2u);
  EXPECT_TRUE(r.skipToDepth(1));
  EXPECT_EQ(r.next(), T::Close);
  EXPECT_EQ(r.next(), T::End);
}

TEST(SExprReader, CallerGrammarErrorsCarryTheTokenOffset) {
  SExprReader r("(RSX 0 1)");
  r.next();
  r.next();
  EXPECT_EQ(r.fail("expected RSG or RDS, found 'RSX'"), SExprReader::Token::Error);
  EXPECT_EQ(r.next(), SExprReader::Token::Error);
  EXPECT_EQ(r.error("msg 3").message, "msg 3: byte 1: expected RSG or RDS, found 'RSX'");
}

TEST(SExprWriter, WritesServerStyleTextThatParsesBack) {
  SExprWriter w;
  w.open().pair("time", 0.04).pair("play_mode", 1.0).close();
  w.open("RDS").integer(0).integer(1).close();
  w.open("beam").number(-2).number(1e-8).number(-0.0).close();
  w.open("teamname", true).atom("LeftTeam").close();
  EXPECT_EQ(w.view(), "((time 0.04)(play_mode 1))(RDS 0 1)(beam -2 1e-08 -0) (teamname LeftTeam)");
  EXPECT_EQ(w.depth(), 0);
  auto tree = parseSExpr(w.view());
  ASSERT_TRUE(tree.ok());
  EXPECT_EQ(tree->root().size(), 4u);
  EXPECT_DOUBLE_EQ(*tree->root().child(2).number(2), 1e-8);
  const std::string taken = w.take();
  EXPECT_EQ(w.size(), 0u);
  EXPECT_FALSE(taken.empty());
}

}  // namespace
}  // namespace scorpius::protocol
