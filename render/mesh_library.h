#pragma once
// MeshLibrary: the project's OBJ models (assets/models/), loaded once with assimp into GPU
// buffers and drawn per instance with a model matrix.

#include <array>
#include <filesystem>
#include <string_view>

#include "render/gl_api.h"
#include "soccer/result.h"

namespace scorpius::render {

enum class Model : std::uint8_t {
  UnitSphere,
  UnitBox,
  UnitCylinder,
  Ball,
  NaoTorso,
  NaoHead,
  NaoUpperArm,
  NaoLowerArm,
  NaoThigh,
  NaoShank,
  NaoFoot,
};
inline constexpr std::size_t kModelCount = 11;

// File names under <assetDir>/models/, in Model order.
inline constexpr std::array<std::string_view, kModelCount> kModelFiles = {
    "unit_sphere.obj", "unit_box.obj",  "unit_cylinder.obj", "ball.obj",
    "nao_torso.obj",   "nao_head.obj",  "nao_upper_arm.obj", "nao_lower_arm.obj",
    "nao_thigh.obj",   "nao_shank.obj", "nao_foot.obj"};

class MeshLibrary {
 public:
  static Result<MeshLibrary> load(const std::filesystem::path& assetDir);
  ~MeshLibrary();
  MeshLibrary(MeshLibrary&& other) noexcept;
  MeshLibrary& operator=(MeshLibrary&&) = delete;
  MeshLibrary(const MeshLibrary&) = delete;
  MeshLibrary& operator=(const MeshLibrary&) = delete;

  // Draws one model with whatever program and uniforms are bound.
  void draw(Model model) const;
  [[nodiscard]] int triangleCount(Model model) const;

 private:
  MeshLibrary() = default;
  struct GpuMesh {
    GLuint vao = 0, vbo = 0, ebo = 0;
    GLsizei indexCount = 0;
  };
  static Result<GpuMesh> loadOne(const std::filesystem::path& file);
  std::array<GpuMesh, kModelCount> meshes_{};
};

}  // namespace scorpius::render
