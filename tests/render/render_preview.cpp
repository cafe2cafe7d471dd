// A small tool for looking at frames while developing: renders the test scenes from every
// camera into PNGs. Usage: render_preview OUT_DIR
#include <cstdio>
#include <string>

#include "render/png_writer.h"
#include "test_scenes.h"

int main(int argc, char** argv) {
  using namespace scorpius::render;
  if (argc != 2) {
    std::fprintf(stderr, "usage: render_preview OUT_DIR\n");
    return 2;
  }
  auto renderer = Renderer::create(testing::testRenderOptions(CameraKind::Broadcast));
  if (!renderer) {
    std::fprintf(stderr, "%s\n", renderer.error().message.c_str());
    return 1;
  }
  const auto frame = testing::sphereKickOff();
  for (std::size_t i = 0; i < kCameraNames.size(); ++i) {
    (*renderer)->setCamera(static_cast<CameraKind>(i));
    for (const bool overlays : {false, true}) {
      const DrawList list = overlays ? testing::overlaySampler() : DrawList{};
      auto image = (*renderer)->render(frame, list);
      if (!image) {
        std::fprintf(stderr, "%s\n", image.error().message.c_str());
        return 1;
      }
      auto png = encodePng(*image);
      const std::string path = std::string(argv[1]) + "/" + std::string(kCameraNames[i]) +
                               (overlays ? "_overlays" : "") + ".png";
      if (!png || !writeFileAtomically(path, *png)) return 1;
      std::printf("%s\n", path.c_str());
    }
  }
  return 0;
}
