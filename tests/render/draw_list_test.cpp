// DrawList is plain data: commands keep their primitive, layer, space and source.

#include <gtest/gtest.h>

#include <cmath>

#include "render/draw_list.h"

namespace scorpius::render {
namespace {

using V = Eigen::Vector3d;

TEST(DrawList, CommandsCarryTheCurrentLayerSpaceAndSource) {
  DrawList list;
  list.setLayer(3);
  list.setSource(Source{7, 1, "pass"});
  list.addCone(V(1, 2, 0), 0.5, 0.2, 4.0, {1, 0, 0, 0.5f});
  list.setSpace(Space::Screen);
  list.setLayer(9);
  list.addText(V(10, 20, 0), "legend", {1, 1, 1, 1}, 16.0f, TextAnchor::Centre, true);
  ASSERT_EQ(list.size(), 2U);
  const DrawCmd& cone = list.commands()[0];
  EXPECT_EQ(cone.layer, 3);
  EXPECT_EQ(cone.space, Space::World);
  EXPECT_EQ(cone.source.playerUnum, 7);
  EXPECT_EQ(cone.source.check, "pass");
  ASSERT_TRUE(std::holds_alternative<Cone>(cone.shape));
  EXPECT_DOUBLE_EQ(std::get<Cone>(cone.shape).length, 4.0);
  const DrawCmd& text = list.commands()[1];
  EXPECT_EQ(text.layer, 9);
  EXPECT_EQ(text.space, Space::Screen);
  EXPECT_EQ(std::get<Text>(text.shape).text, "legend");
  EXPECT_TRUE(std::get<Text>(text.shape).bold);
}

TEST(DrawList, AppendKeepsOrderAndClearEmpties) {
  DrawList a, b;
  a.addLine(V(0, 0, 0), V(1, 0, 0), {1, 1, 1, 1}, 2.0f);
  b.addDisc(V(0, 0, 0), 1.0, {1, 1, 1, 1}, false, 3.0f);
  b.addPolyline({V(0, 0, 0), V(1, 1, 0)}, {1, 1, 1, 1}, 1.0f, true);
  a.append(b);
  ASSERT_EQ(a.size(), 3U);
  EXPECT_TRUE(std::holds_alternative<Line>(a.commands()[0].shape));
  EXPECT_FALSE(std::get<Disc>(a.commands()[1].shape).filled);
  EXPECT_TRUE(std::get<Polyline>(a.commands()[2].shape).closed);
  a.clear();
  EXPECT_TRUE(a.empty());
}

}  // namespace
}  // namespace scorpius::render
