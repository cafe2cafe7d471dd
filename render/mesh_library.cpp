#include "render/mesh_library.h"

#include <string>
#include <utility>
#include <vector>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

namespace scorpius::render {

Result<MeshLibrary::GpuMesh> MeshLibrary::loadOne(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    return Error{file.string() + ": model file not found"};
  }
  Assimp::Importer importer;
  // Explicit flags, not the MaxQuality preset, which splits meshes (rendering-stack.md 4).
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_GenNormals);
  if (scene == nullptr || scene->mNumMeshes == 0) {
    return Error{file.string() + ": cannot load model: " + importer.GetErrorString()};
  }
  std::vector<float> vertices;  // x y z nx ny nz
  std::vector<GLuint> indices;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const auto base = static_cast<GLuint>(vertices.size() / 6);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      const aiVector3D n = mesh->HasNormals() ? mesh->mNormals[v] : aiVector3D(0, 0, 1);
      vertices.insert(vertices.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      for (unsigned i = 0; i < 3; ++i) indices.push_back(base + face.mIndices[i]);
    }
  }
  GpuMesh gpu;
  glGenVertexArrays(1, &gpu.vao);
  glBindVertexArray(gpu.vao);
  glGenBuffers(1, &gpu.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
               vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &gpu.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)),
               indices.data(), GL_STATIC_DRAW);
  constexpr GLsizei kStride = 6 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, kStride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, kStride,
                        reinterpret_cast<const void*>(3 * sizeof(float)));  // NOLINT: GL offset
  glBindVertexArray(0);
  gpu.indexCount = static_cast<GLsizei>(indices.size());
  return gpu;
}

Result<MeshLibrary> MeshLibrary::load(const std::filesystem::path& assetDir) {
  MeshLibrary library;
  for (std::size_t i = 0; i < kModelCount; ++i) {
    auto mesh = loadOne(assetDir / "models" / std::string(kModelFiles[i]));
    if (!mesh) return mesh.error();
    library.meshes_[i] = *mesh;
  }
  return library;
}

MeshLibrary::~MeshLibrary() {
  for (auto& mesh : meshes_) {
    if (mesh.vao != 0) glDeleteVertexArrays(1, &mesh.vao);
    if (mesh.vbo != 0) glDeleteBuffers(1, &mesh.vbo);
    if (mesh.ebo != 0) glDeleteBuffers(1, &mesh.ebo);
  }
}

MeshLibrary::MeshLibrary(MeshLibrary&& other) noexcept
    : meshes_(std::exchange(other.meshes_, {})) {}

void MeshLibrary::draw(Model model) const {
  const GpuMesh& mesh = meshes_[static_cast<std::size_t>(model)];
  glBindVertexArray(mesh.vao);
  glDrawElements(GL_TRIANGLES, mesh.indexCount, GL_UNSIGNED_INT, nullptr);
}

int MeshLibrary::triangleCount(Model model) const {
  return meshes_[static_cast<std::size_t>(model)].indexCount / 3;
}

}  // namespace scorpius::render
