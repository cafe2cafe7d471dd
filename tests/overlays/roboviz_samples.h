#pragma once
// RoboViz datagrams for the tests: the worked bytes of roboviz-drawing-protocol.md section 4.1
// verbatim, and a set with every command type built with our encoder.

#include <cstdint>
#include <vector>

namespace scorpius::overlays::testing {

using Bytes = std::vector<std::uint8_t>;

Bytes hexBytes(const char* hex);  // "01 01 30 2E ..." -> bytes

// Section 4.1, as printed there.
Bytes referenceSwapL01();          // swap "L.01." (8 bytes)
Bytes referenceLine();             // line (0,0,0)->(1,2,0.5), thickness 3, red, set L.01.pass (57)
Bytes referenceCircle();           // circle (-3.5, 1.25) r 2, thickness 2, yellow, L.01.zone (39)
Bytes referenceTriangle();         // pass cone, RGBA (0,128,255,64), set L.01.cone (71)
Bytes referenceAnnotation();       // "Danger" at (1,2,0.5), white, set L.01.txt (39)
Bytes referenceAgentAnnotation();  // left #6, green, "pass->9" (14)

// Every shape type, agent texts and swaps for a drawing: two agents' animated sets
// (L.07. and L.10.) in several datagrams of at most 512 bytes, then swap("L.07.") and
// swap("L.10.").
std::vector<Bytes> everyShapeDatagrams();

}  // namespace scorpius::overlays::testing
