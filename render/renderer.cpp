#include "render/renderer.h"

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "render/cpu_passes.h"
#include "render/field_mesh.h"
#include "render/font_atlas.h"
#include "render/gl_context.h"
#include "render/gl_framebuffer.h"
#include "render/gl_program.h"
#include "render/ground_overlays.h"
#include "render/mesh_library.h"
#include "render/osmesa_context.h"
#include "render/overlay_tessellator.h"
#include "render/palette.h"
#include "render/scene_instances.h"
#include "render/scene_labels.h"
#include "render/screen_compositor.h"
#include "render/screen_tiles.h"
#include "render/vertex_batch.h"

namespace scorpius::render {
namespace {

constexpr int kContextSize_px = 16;  // the context's own framebuffer is never drawn into

bool sameField(const FieldGeometry& a, const FieldGeometry& b) {
  return a.length_m == b.length_m && a.width_m == b.width_m && a.goalWidth_m == b.goalWidth_m &&
         a.goalDepth_m == b.goalDepth_m && a.goalHeight_m == b.goalHeight_m &&
         a.penaltyLength_m == b.penaltyLength_m && a.penaltyWidth_m == b.penaltyWidth_m &&
         a.centreCircleRadius_m == b.centreCircleRadius_m && a.lineWidth_m == b.lineWidth_m;
}

Status checkSide(const char* name, int value) {
  if (value >= 1 && value <= kMaxImageSize_px) return Ok{};
  return Error{std::string("render: ") + name + " " + std::to_string(value) + " px is not in 1.." +
               std::to_string(kMaxImageSize_px)};
}

// Pixels (top-left origin) to clip space, for Space::Screen ranges.
Eigen::Matrix4f screenProjection(int width, int height) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 0) = 2.0f / static_cast<float>(width);
  m(0, 3) = -1.0f;
  m(1, 1) = -2.0f / static_cast<float>(height);
  m(1, 3) = 1.0f;
  return m;
}

// What the background of this frame needs: a copy of the saved one, or drawing with the first
// `baked` ground overlays, and whether to save it for the frames after.
struct BackgroundPlan {
  bool restore = false;
  std::size_t baked = 0;
  bool save = false;
};

// The draw order without the ground commands the background already holds.
std::vector<const DrawCmd*> afterBackground(const GroundPrefix& prefix, std::size_t baked) {
  std::vector<const DrawCmd*> rest;
  rest.reserve(prefix.ordered.size());
  std::size_t next = 0;  // next baked ground command to skip
  for (std::size_t i = 0; i < prefix.ordered.size(); ++i) {
    if (next < baked && prefix.ground[next] == i) {
      ++next;
    } else {
      rest.push_back(prefix.ordered[i]);
    }
  }
  return rest;
}

}  // namespace

struct Renderer::Gpu {
  Gpu(std::unique_ptr<GlContext> c, GlProgram l, GlProgram p, GlProgram t, MeshLibrary m,
      std::unique_ptr<FontAtlas> f, GlFramebuffer fb)
      : context(std::move(c)),
        lit(std::move(l)),
        plain(std::move(p)),
        textured(std::move(t)),
        unlit{plain.id(), plain.uniform("u_mvp"), textured.id(), textured.uniform("u_mvp")},
        meshes(std::move(m)),
        fonts(std::move(f)),
        framebuffer(std::move(fb)) {}
  std::unique_ptr<GlContext> context;
  GlProgram lit, plain, textured;
  UnlitPrograms unlit;
  MeshLibrary meshes;
  std::unique_ptr<FontAtlas> fonts;
  GlFramebuffer framebuffer;
  FieldGeometry builtField;
  bool fieldBuilt = false;
  // The background is saved when the same view comes twice in a row (a fixed camera), so a
  // moving camera (ball-follow) does not pay for a copy it never reuses. It also holds the
  // ground overlays that were the same in two frames in a row (ground_overlays.h).
  bool backgroundSaved = false;
  Eigen::Matrix4f backgroundView = Eigen::Matrix4f::Zero();
  Eigen::Matrix4f lastView = Eigen::Matrix4f::Zero();
  std::vector<DrawCmd> lastGround;   // the previous frame's ground prefix
  std::vector<DrawCmd> savedGround;  // the ground commands inside the saved background
  VertexBatch grass, markings, nets, ground;
  // The CPU's ground overlays (cpuGround below) as world triangles on the way to pixels.
  VertexBatch groundWorld;
  // This frame's batches that the CPU passes read (ground overlays in pixels, overlays,
  // labels): handed to the finisher of a deferred frame, and taken again from the pool.
  std::shared_ptr<BatchPool> pool = std::make_shared<BatchPool>();
  std::unique_ptr<FrameBatches> batches = std::make_unique<FrameBatches>();
  // Sky, grass and markings are drawn with alpha 0 so the CPU knows the bare field's pixels
  // (ScreenCompositor::OnFieldOnly); every read-back frame gets alpha 255 again.
  bool fieldAlphaZero = false;
  VertexStream grassStream, markingsStream, netsStream, overlayStream, labelStream, groundStream;
  std::vector<MeshInstance> instances;
  ScreenTileCache screenTiles;  // the CPU screen overlays of the last frame, tile by tile
  ScreenTileCache labelTiles;   // the same for the player numbers and the HUD

  void rebuildField(const FieldGeometry& field);
  BackgroundPlan planBackground(const Eigen::Matrix4f& vp, const GroundPrefix& prefix) const;
  BackgroundPlan planCpuBackground(const Eigen::Matrix4f& vp, const GroundPrefix& prefix) const;
  void prepareGround(const GroundPrefix& prefix, const BackgroundPlan& plan,
                     const CameraView& camera, const Viewport& viewport);
  Status drawBackground(const Eigen::Matrix4f& vp, const BackgroundPlan& plan,
                        const GroundPrefix& prefix);
  void drawLit(const CameraView& camera);
  bool tessellateGround(const GroundPrefix& prefix, const CameraView& camera,
                        const Viewport& viewport);
};

void Renderer::Gpu::rebuildField(const FieldGeometry& field) {
  grass.clear();
  markings.clear();
  nets.clear();
  appendGrass(field, grass);
  appendMarkings(field, markings);
  appendNets(field, nets);
  grassStream.upload(grass);
  markingsStream.upload(markings);
  netsStream.upload(nets);
  builtField = field;
  fieldBuilt = true;
  backgroundSaved = false;
}

BackgroundPlan Renderer::Gpu::planBackground(const Eigen::Matrix4f& vp,
                                             const GroundPrefix& prefix) const {
  const bool sameView = vp == lastView;
  const std::size_t stable = sameView ? commonGroundCount(prefix, lastGround) : 0;
  const bool savedFits = backgroundSaved && vp == backgroundView && savedGround.size() >= stable &&
                         commonGroundCount(prefix, savedGround) == savedGround.size();
  if (savedFits) return {true, savedGround.size(), false};
  return {false, stable, sameView};
}

// With the CPU's ground overlays: a background with every ground overlay baked when all of
// them held still since the last frame (a paused match, a still decision state: one copy of
// the saved frame then, not a CPU pass per frame), else the bare field they are drawn on.
BackgroundPlan Renderer::Gpu::planCpuBackground(const Eigen::Matrix4f& vp,
                                                const GroundPrefix& prefix) const {
  const bool sameView = vp == lastView;
  const std::size_t count = prefix.ground.size();
  const bool allStill = sameView && count > 0 && lastGround.size() == count &&
                        commonGroundCount(prefix, lastGround) == count;
  const std::size_t baked = allStill ? count : 0;
  const bool savedFits = backgroundSaved && vp == backgroundView && savedGround.size() == baked &&
                         commonGroundCount(prefix, savedGround) == baked;
  if (savedFits) return {true, baked, false};
  return {false, baked, sameView};
}

// Remembers this frame's ground prefix for the next one and tessellates the part to bake.
void Renderer::Gpu::prepareGround(const GroundPrefix& prefix, const BackgroundPlan& plan,
                                  const CameraView& camera, const Viewport& viewport) {
  if (lastGround.size() != prefix.ground.size() ||
      commonGroundCount(prefix, lastGround) != prefix.ground.size()) {
    lastGround = groundCopies(prefix, prefix.ground.size());
  }
  if (plan.restore || plan.baked == 0) return;
  ground.clear();
  tessellateCommands(groundCommands(prefix, plan.baked), camera, viewport, *fonts, ground);
  groundStream.upload(ground);
}

// Sky, grass, markings and the first `plan.baked` ground overlays: drawn, or copied from the
// saved background of the same view.
Status Renderer::Gpu::drawBackground(const Eigen::Matrix4f& vp, const BackgroundPlan& plan,
                                     const GroundPrefix& prefix) {
  lastView = vp;
  if (plan.restore) {
    framebuffer.restoreBackground();
    return Ok{};
  }
  glClearColor(palette::kSky.r, palette::kSky.g, palette::kSky.b, fieldAlphaZero ? 0.0f : 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (fieldAlphaZero) glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  grassStream.draw(grass, Space::World, unlit, vp);
  glDisable(GL_DEPTH_TEST);  // markings lie on the grass: nothing else is drawn yet
  markingsStream.draw(markings, Space::World, unlit, vp);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (plan.baked > 0) {  // so do the ground overlays: blended in their order, no depth test
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    groundStream.draw(ground, Space::World, unlit, vp);
    glDisable(GL_BLEND);
  }
  if (!plan.save) return Ok{};
  if (auto saved = framebuffer.saveBackground(); !saved) return saved;
  backgroundSaved = true;
  backgroundView = vp;
  savedGround = groundCopies(prefix, plan.baked);
  return Ok{};
}

bool Renderer::Gpu::tessellateGround(const GroundPrefix& prefix, const CameraView& camera,
                                     const Viewport& viewport) {
  batches->groundScreen.clear();
  return tessellateGroundOnScreen(groundCommands(prefix, prefix.ground.size()), camera, viewport,
                                  *fonts, groundWorld, batches->groundScreen);
}

void Renderer::Gpu::drawLit(const CameraView& camera) {
  glUseProgram(lit.id());
  const GLint mvpAt = lit.uniform("u_mvp"), normalAt = lit.uniform("u_normal");
  const GLint colourAt = lit.uniform("u_colour");
  const Eigen::Matrix4f vp = camera.viewProjection();
  // Every model is closed and wound counter-clockwise seen from outside, so back faces are
  // always hidden: culling them halves llvmpipe's triangle setup for the players. A mirroring
  // transform (negative determinant) turns the winding round.
  glEnable(GL_CULL_FACE);
  for (const MeshInstance& instance : instances) {
    const Eigen::Matrix4f mvp = vp * instance.world;
    const Eigen::Matrix3f linear = instance.world.block<3, 3>(0, 0);
    glFrontFace(linear.determinant() < 0.0f ? GL_CW : GL_CCW);
    const Eigen::Matrix3f normal = linear.inverse().transpose();
    glUniformMatrix4fv(mvpAt, 1, GL_FALSE, mvp.data());
    glUniformMatrix3fv(normalAt, 1, GL_FALSE, normal.data());
    glUniform4f(colourAt, instance.colour.r, instance.colour.g, instance.colour.b,
                instance.colour.a);
    meshes.draw(instance.model);
  }
  glFrontFace(GL_CCW);
  glDisable(GL_CULL_FACE);
}

Status validateRenderOptions(const RenderOptions& options) {
  if (auto ok = checkSide("width", options.width); !ok) return ok;
  if (auto ok = checkSide("height", options.height); !ok) return ok;
  return Ok{};
}

Result<std::unique_ptr<Renderer>> Renderer::create(const RenderOptions& options) {
  if (auto valid = validateRenderOptions(options); !valid) return valid.error();
  auto fonts = FontAtlas::create(options.fontDir);  // before GL: a missing file fails fast
  if (!fonts) return fonts.error();
  auto context = createOsMesaContext(kContextSize_px, kContextSize_px);
  if (!context) return context.error();
  auto lit = buildLitProgram();
  if (!lit) return lit.error();
  auto plain = buildPlainProgram();
  if (!plain) return plain.error();
  auto textured = buildTexturedProgram();
  if (!textured) return textured.error();
  auto meshes = MeshLibrary::load(options.assetDir);
  if (!meshes) return meshes.error();
  auto framebuffer = GlFramebuffer::create(options.width, options.height, options.msaa);
  if (!framebuffer) return framebuffer.error();
  auto gpu = std::make_unique<Gpu>(std::move(*context), std::move(*lit), std::move(*plain),
                                   std::move(*textured), std::move(*meshes), std::move(*fonts),
                                   std::move(*framebuffer));
  glUseProgram(gpu->textured.id());
  glUniform1i(gpu->textured.uniform("u_atlas"), 0);
  return std::unique_ptr<Renderer>(new Renderer(options, std::move(gpu)));
}

Renderer::Renderer(RenderOptions options, std::unique_ptr<Gpu> gpu)
    : options_(std::move(options)), gpu_(std::move(gpu)) {}

Renderer::~Renderer() {
  if (gpu_ && gpu_->context) gpu_->context->makeCurrent();  // GL objects die in this context
}

Result<Image> Renderer::render(const Frame& frame, const DrawList& overlays) {
  Image image;
  if (auto ok = renderInto(frame, overlays, image); !ok) return ok.error();
  return image;
}

Status Renderer::renderInto(const Frame& frame, const DrawList& overlays, Image& out) {
  return drawFrame(frame, overlays, out, nullptr);
}

Result<std::unique_ptr<ImageFinisher>> Renderer::renderDeferred(const Frame& frame,
                                                                const DrawList& overlays,
                                                                Image& out) {
  std::optional<CpuPasses> passes;
  if (Status drawn = drawFrame(frame, overlays, out, &passes); !drawn) return drawn.error();
  if (!passes) return std::unique_ptr<ImageFinisher>();  // GL drew everything
  Gpu& g = *gpu_;
  auto finisher = std::make_unique<FrameFinisher>(std::move(*passes), std::move(g.batches), g.pool);
  g.batches = g.pool->take();
  return std::unique_ptr<ImageFinisher>(std::move(finisher));
}

Status Renderer::drawFrame(const Frame& frame, const DrawList& overlays, Image& out,
                           std::optional<CpuPasses>* deferred) {
  Gpu& g = *gpu_;
  if (!g.context->makeCurrent()) return Error{"render: cannot make the GL context current"};
  if (!g.fieldBuilt || !sameField(g.builtField, frame.field)) g.rebuildField(frame.field);
  const Viewport viewport{options_.width, options_.height};
  const CameraView camera = makeCamera(options_.camera, frame, viewport.width, viewport.height);
  const Eigen::Matrix4f vp = camera.viewProjection();
  const Eigen::Matrix4f screen = screenProjection(viewport.width, viewport.height);

  g.instances.clear();
  appendGoalFrames(frame.field, g.instances);
  appendBall(frame, camera, g.instances);
  appendPlayers(frame, g.instances);
  DrawList labels;
  appendPlayerNumbers(frame, camera, viewport, labels);
  appendHud(frame, viewport, *g.fonts, labels);
  const GroundPrefix prefix = findGroundPrefix(overlays);
  // With the CPU compositor the ground overlays are blended on the CPU over the pixels that
  // are still bare field after GL drew everything else (ScreenCompositor::OnFieldOnly): the
  // frame a baked background gives, for the price of the pixels they cover instead of
  // llvmpipe's set-up and fill of every thin line (docs/rendering.md). Only ground overlays
  // that all held still are baked then (planCpuBackground).
  const bool groundCapable = options_.cpuScreenOverlays && !options_.msaa;
  if (g.fieldAlphaZero != groundCapable) {
    g.fieldAlphaZero = groundCapable;
    g.backgroundSaved = false;  // saved with the other alpha
  }
  const BackgroundPlan plan =
      groundCapable ? g.planCpuBackground(vp, prefix) : g.planBackground(vp, prefix);
  g.prepareGround(prefix, plan, camera, viewport);
  bool cpuGround = groundCapable && plan.baked == 0 && !prefix.ground.empty() &&
                   g.tessellateGround(prefix, camera, viewport);
  g.batches->overlays.clear();
  g.batches->labels.clear();
  tessellateCommands(afterBackground(prefix, cpuGround ? prefix.ground.size() : plan.baked), camera,
                     viewport, *g.fonts, g.batches->overlays);
  tessellateOverlays(labels, camera, viewport, *g.fonts, g.batches->labels);
  // Decided before the upload: the CPU compositor's screen vertices need not go to GL.
  const bool cpuScreen = options_.cpuScreenOverlays && !options_.msaa &&
                         canCompositeScreenRanges(g.batches->overlays, *g.fonts);
  lastScreenOnCpu_ = cpuScreen;
  // The labels go to the CPU too then, after the ground overlays: drawn by GL before them,
  // their translucent edges would hide the ground overlays under them from the CPU. So when
  // the screen pass goes to GL (a RoboViz screen line), GL draws the ground overlays as well,
  // under the labels, as for a vertex behind the camera (the screen ranges stay the same).
  const bool cpuLabels = cpuScreen && canCompositeScreenRanges(g.batches->labels, *g.fonts);
  if (cpuGround && !cpuLabels) {
    cpuGround = false;
    g.batches->overlays.clear();
    tessellateCommands(afterBackground(prefix, plan.baked), camera, viewport, *g.fonts,
                       g.batches->overlays);
  }
  g.overlayStream.upload(g.batches->overlays, !cpuScreen);
  g.labelStream.upload(g.batches->labels, !cpuLabels);

  g.framebuffer.bindForDrawing();
  glDisable(GL_CULL_FACE);
  if (auto drawn = g.drawBackground(vp, plan, prefix); !drawn) return drawn;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  g.drawLit(camera);
  // Translucent things test depth but do not write it, so they never hide each other.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  g.netsStream.draw(g.nets, Space::World, g.unlit, vp);
  g.overlayStream.draw(g.batches->overlays, Space::World, g.unlit, vp);
  glDisable(GL_DEPTH_TEST);
  if (!cpuLabels) g.labelStream.draw(g.batches->labels, Space::Screen, g.unlit, screen);
  if (!cpuScreen) g.overlayStream.draw(g.batches->overlays, Space::Screen, g.unlit, screen);
  glDepthMask(GL_TRUE);
  CpuPasses passes;
  const bool anyPass = groundCapable || cpuScreen;
  if (anyPass) {
    if (cpuLabels) {
      passes.labels =
          std::make_unique<ScreenCompositor>(g.batches->labels, *g.fonts, &g.labelTiles);
      passes.labelTiles = &g.labelTiles;
    }
    if (cpuScreen) {
      passes.screen =
          std::make_unique<ScreenCompositor>(g.batches->overlays, *g.fonts, &g.screenTiles);
      passes.screenTiles = &g.screenTiles;
    }
    // No tile cache: a match's ground overlays change nearly every frame, and its misses cost
    // more than its hits save (measured on a replay, docs/performance.md).
    if (cpuGround) {
      passes.ground = std::make_unique<ScreenCompositor>(g.batches->groundScreen, *g.fonts, nullptr,
                                                         ScreenCompositor::OnFieldOnly{});
    }
  }
  if (!anyPass) {
    g.framebuffer.readInto(out);
  } else {
    // Deferred, the ground overlays and alpha stay here, on the rows just read back; the labels
    // and the screen overlays, which touch only their own pixels, go to the finisher. Their
    // colours do not depend on the alpha under them, and alpha 255 stays 255, so the bytes are
    // the same.
    const bool later = deferred != nullptr;
    if (!later) passes.beginFrame(options_.width, options_.height);
    g.framebuffer.readInto(
        out, [&](Image& image, int begin, int end) { passes.readBand(image, begin, end, later); });
    if (later) {
      passes.ground.reset();
      *deferred = std::move(passes);
    }
  }
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) return Error{"render: GL error 0x" + std::to_string(error)};
  return Ok{};
}

}  // namespace scorpius::render
