// Mesh loading through assimp (rv/geometry/mesh_io.hpp; rules in its header comment).
#include "rv/geometry/mesh_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include <spdlog/spdlog.h>

#include "ply_binary.hpp"
#include "rv/core/error.hpp"
#include "rv/geometry/mesh_checks.hpp"

namespace rv::geometry {
namespace {

enum class Format { obj, ply, gltf };

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& field,
                       const std::string& expected, const std::string& got,
                       const std::string& what) {
  throw rv::Error(
      rv::ErrorContext{.file = path.string(), .field = field, .expected = expected, .got = got},
      what);
}

Format format_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".obj")
    return Format::obj;
  if (ext == ".ply")
    return Format::ply;
  if (ext == ".gltf" || ext == ".glb")
    return Format::gltf;
  fail(path, "extension", ".obj, .ply, .gltf or .glb", "'" + path.extension().string() + "'",
       "unknown mesh format");
}

// A 4x4 affine transform in double (row-major, column vectors, as aiMatrix4x4 stores it).
struct Affine {
  double m[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
  static Affine from(const aiMatrix4x4& a) {
    Affine r;
    const ai_real* rows[3] = {a[0], a[1], a[2]};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j)
        r.m[i][j] = static_cast<double>(rows[i][j]);
    return r;
  }
  Affine operator*(const Affine& b) const {
    Affine r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) {
        double s = j == 3 ? m[i][3] : 0.0;
        for (int k = 0; k < 3; ++k)
          s += m[i][k] * b.m[k][j];
        r.m[i][j] = s;
      }
    return r;
  }
  double determinant() const {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
};

class Merger {
 public:
  Merger(const std::filesystem::path& path, const aiScene& scene, Format format)
      : path_(path), scene_(scene), format_(format) {
    for (unsigned i = 0; i < scene.mNumMeshes; ++i)
      if ((scene.mMeshes[i]->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) &&
          scene.mMeshes[i]->HasTextureCoords(0))
        any_texcoords_ = true;
  }

  void visit(const aiNode& node, const Affine& parent) {
    const Affine world = parent * Affine::from(node.mTransformation);
    for (unsigned k = 0; k < node.mNumMeshes; ++k)
      add(*scene_.mMeshes[node.mMeshes[k]], world);
    for (unsigned c = 0; c < node.mNumChildren; ++c)
      visit(*node.mChildren[c], world);
  }

  Mesh finish() {
    if (skipped_primitives_ > 0)
      spdlog::info("{}: {} points or lines left out (only triangles are rendered)", path_.string(),
                   skipped_primitives_);
    if (missing_texcoords_)
      spdlog::warn("{}: some parts have no texture coordinates; they get (0, 0)", path_.string());
    return std::move(mesh_);
  }

 private:
  std::uint32_t material_index(unsigned assimp_index) {
    std::string name = "material" + std::to_string(assimp_index);
    if (assimp_index < scene_.mNumMaterials) {
      aiString s;
      if (scene_.mMaterials[assimp_index]->Get(AI_MATKEY_NAME, s) == AI_SUCCESS && s.length > 0)
        name = s.C_Str();
    }
    const auto [it, inserted] =
        material_ids_.emplace(name, static_cast<std::uint32_t>(mesh_.materials.size()));
    if (inserted)
      mesh_.materials.push_back(name);
    return it->second;
  }

  std::uint32_t add_vertex(const std::array<float, 3>& p, const std::array<float, 2>& uv) {
    if (format_ == Format::obj) {
      // assimp gives each OBJ face corner its own vertex: join on exact (position, texcoord).
      // +0.0f makes -0 and +0 one key.
      const std::array<std::uint32_t, 5> key{
          std::bit_cast<std::uint32_t>(p[0] + 0.0F), std::bit_cast<std::uint32_t>(p[1] + 0.0F),
          std::bit_cast<std::uint32_t>(p[2] + 0.0F), std::bit_cast<std::uint32_t>(uv[0] + 0.0F),
          std::bit_cast<std::uint32_t>(uv[1] + 0.0F)};
      const auto [it, inserted] =
          joined_.emplace(key, static_cast<std::uint32_t>(mesh_.positions_m.size()));
      if (!inserted)
        return it->second;
    }
    mesh_.positions_m.push_back(p);
    if (any_texcoords_)
      mesh_.texcoords.push_back(uv);
    return static_cast<std::uint32_t>(mesh_.positions_m.size() - 1);
  }

  void add(const aiMesh& m, const Affine& world) {
    if (!(m.mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) {
      skipped_primitives_ += m.mNumFaces;
      return;
    }
    const bool has_uv = m.HasTextureCoords(0);
    if (any_texcoords_ && !has_uv)
      missing_texcoords_ = true;
    const bool flip = world.determinant() < 0.0;  // a mirroring transform reverses winding
    const std::uint32_t material = material_index(m.mMaterialIndex);
    std::vector<std::uint32_t> local(m.mNumVertices);
    for (unsigned i = 0; i < m.mNumVertices; ++i) {
      const aiVector3D& v = m.mVertices[i];
      double q[3];
      for (int r = 0; r < 3; ++r)
        q[r] = world.m[r][0] * static_cast<double>(v.x) + world.m[r][1] * static_cast<double>(v.y) +
               world.m[r][2] * static_cast<double>(v.z) + world.m[r][3];
      // glTF 2 (+y up, +z front, +x left; glTF 2.0 spec §3.4 "Coordinate system and units")
      // into the vehicle frame (x forward, y left, z up): a cyclic permutation, winding kept.
      const std::array<float, 3> p =
          format_ == Format::gltf
              ? std::array<float, 3>{static_cast<float>(q[2]), static_cast<float>(q[0]),
                                     static_cast<float>(q[1])}
              : std::array<float, 3>{static_cast<float>(q[0]), static_cast<float>(q[1]),
                                     static_cast<float>(q[2])};
      const std::array<float, 2> uv =
          has_uv ? std::array<float, 2>{m.mTextureCoords[0][i].x, m.mTextureCoords[0][i].y}
                 : std::array<float, 2>{0.0F, 0.0F};
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
        fail(path_,
             "vertex " + std::to_string(i) +
                 (m.mName.length > 0 ? " of part '" + std::string(m.mName.C_Str()) + "'"
                                     : std::string()),
             "finite coordinates",
             std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z),
             "non-finite vertex coordinate");
      local[i] = add_vertex(p, uv);
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) {
        ++skipped_primitives_;
        continue;
      }
      std::array<std::uint32_t, 3> tri{};
      for (int c = 0; c < 3; ++c) {
        const unsigned k = face.mIndices[c];
        if (k >= m.mNumVertices)
          fail(path_, "face " + std::to_string(f),
               "vertex indices below " + std::to_string(m.mNumVertices), std::to_string(k),
               "vertex index out of range");
        tri[static_cast<std::size_t>(c)] = local[k];
      }
      if (flip)
        std::swap(tri[1], tri[2]);
      mesh_.triangles.push_back(tri);
      mesh_.triangle_material.push_back(material);
    }
  }

  struct KeyHash {
    std::size_t operator()(const std::array<std::uint32_t, 5>& k) const noexcept {
      std::uint64_t h = 1469598103934665603ULL;  // FNV-1a
      for (const std::uint32_t v : k)
        h = (h ^ v) * 1099511628211ULL;
      return static_cast<std::size_t>(h);
    }
  };

  const std::filesystem::path& path_;
  const aiScene& scene_;
  Format format_;
  Mesh mesh_;
  bool any_texcoords_ = false;
  bool missing_texcoords_ = false;
  std::size_t skipped_primitives_ = 0;
  std::map<std::string, std::uint32_t> material_ids_;
  std::unordered_map<std::array<std::uint32_t, 5>, std::uint32_t, KeyHash> joined_;
};

}  // namespace

Mesh load_mesh(const std::filesystem::path& path) {
  const Format format = format_of(path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    fail(path, "", "an existing mesh file", "no such file", "cannot read the mesh file");
  if (std::filesystem::file_size(path, ec) == 0 || ec)
    fail(path, "", "a mesh", "an empty file", "the mesh file is empty");

  if (format == Format::ply)
    if (std::optional<Mesh> ours = detail::read_renderview_ply(path)) {
      validate_mesh(*ours, path.string());
      return std::move(*ours);
    }

  Assimp::Importer importer;
  // No vertex joining or normal generation: the file's own vertices are kept (see header).
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    fail(path, "", "a valid mesh file", "'" + std::string(importer.GetErrorString()) + "'",
         "assimp cannot read the mesh");
  Merger merger(path, *scene, format);
  merger.visit(*scene->mRootNode, Affine{});
  Mesh mesh = merger.finish();
  if (mesh.triangles.empty())
    fail(path, "triangles", "at least one triangle", "none", "the mesh file holds no triangles");
  validate_mesh(mesh, path.string());
  return mesh;
}

std::array<float, 2> texcoord_at(const Mesh& mesh, std::uint32_t triangle, float u, float v) {
  if (mesh.texcoords.empty())
    throw rv::Error(
        rv::ErrorContext{
            .field = "texcoords", .expected = "a mesh with texture coordinates", .got = "none"},
        "texture coordinate asked of a mesh without them");
  if (triangle >= mesh.triangles.size())
    throw rv::Error(rv::ErrorContext{.field = "triangle",
                                     .expected = "below " + std::to_string(mesh.triangles.size()),
                                     .got = std::to_string(triangle)},
                    "triangle index out of range");
  if (!std::isfinite(u) || !std::isfinite(v))
    throw rv::Error(rv::ErrorContext{.field = "barycentrics",
                                     .expected = "finite u, v",
                                     .got = std::to_string(u) + ", " + std::to_string(v)},
                    "non-finite barycentric coordinates");
  const auto& tri = mesh.triangles[triangle];
  const auto& t0 = mesh.texcoords.at(tri[0]);
  const auto& t1 = mesh.texcoords.at(tri[1]);
  const auto& t2 = mesh.texcoords.at(tri[2]);
  const double w0 = 1.0 - static_cast<double>(u) - static_cast<double>(v);
  std::array<float, 2> r{};
  for (std::size_t c = 0; c < 2; ++c)
    r[c] = static_cast<float>(w0 * static_cast<double>(t0[c]) +
                              static_cast<double>(u) * static_cast<double>(t1[c]) +
                              static_cast<double>(v) * static_cast<double>(t2[c]));
  return r;
}

}  // namespace rv::geometry
