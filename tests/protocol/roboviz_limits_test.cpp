// The cap on shapes the RoboViz drawing state holds (docs/reliability.md), fed with the worked
// circle of roboviz-drawing-protocol.md section 4.1 in ever new sets that are never swapped.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "protocol/roboviz_scene.h"

namespace scorpius::protocol {
namespace {

// 01 00 "-3.500" "1.2500" "2.0000" "2.0000" FF FF 00 "<set>\0"
std::vector<std::uint8_t> circleIn(const std::string& set) {
  std::vector<std::uint8_t> b = {0x01, 0x00};
  for (const char* f : {"-3.500", "1.2500", "2.0000", "2.0000"}) b.insert(b.end(), f, f + 6);
  b.insert(b.end(), {0xff, 0xff, 0x00});
  b.insert(b.end(), set.begin(), set.end());
  b.push_back(0);
  return b;
}

TEST(RoboVizLimits, ShapesOverTheCapAreDroppedAndCounted) {
  RoboVizSets sets(100);
  for (int i = 0; i < 150; ++i) {
    const auto decoded = decodeRoboVizDatagram(circleIn("L.01.zone" + std::to_string(i)));
    ASSERT_FALSE(decoded.error);
    ASSERT_EQ(decoded.commands.size(), 1U);
    sets.apply(decoded.commands);
  }
  EXPECT_EQ(sets.shapeCount(), 100U);
  EXPECT_EQ(sets.droppedShapes(), 50U);
  EXPECT_EQ(sets.sets().size(), 100U);
  // A swap makes them visible; the next swap of an undrawn frame empties and forgets the sets,
  // so the room comes back.
  sets.apply(RvSwap{"L.01."});
  EXPECT_EQ(sets.visible().shapes.size(), 100U);
  EXPECT_EQ(sets.visible().shapes[0].points[0].x(), -3.5);
  sets.apply(RvSwap{"L.01."});
  EXPECT_EQ(sets.shapeCount(), 0U);
  EXPECT_TRUE(sets.sets().empty());
  sets.apply(decodeRoboVizDatagram(circleIn("L.01.zone")).commands);
  EXPECT_EQ(sets.shapeCount(), 1U);
  EXPECT_EQ(RoboVizSets().droppedShapes(), 0U);
}

}  // namespace
}  // namespace scorpius::protocol
