// Mesh loading and writing: OBJ materials and (v, vt) joining, the exact binary PLY round
// trip, an ASCII PLY through assimp, glTF's axis conversion and node transforms, and every
// error naming the file.
#include <doctest/doctest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "rv/core/error.hpp"
#include "rv/geometry/mesh_checks.hpp"
#include "rv/geometry/mesh_io.hpp"
#include "scratch_dir.hpp"

namespace rv::geometry {
namespace {

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// The message of the rv::Error that `f` throws ("" if none).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const rv::Error& e) {
    return e.what();
  }
  return "";
}

std::array<float, 3> at(const Mesh& m, std::uint32_t triangle, int corner) {
  return m.positions_m[m.triangles[triangle][static_cast<std::size_t>(corner)]];
}

TEST_CASE("OBJ: usemtl materials, vt texture coordinates, and (v, vt) pairs joined") {
  const rv::test::TempDir dir("geometry-obj");
  write_text(dir / "paint.mtl", "newmtl olive\nKd 0.3 0.4 0.2\nnewmtl sand\nKd 0.8 0.7 0.5\n");
  write_text(dir / "quad.obj",
             "mtllib paint.mtl\n"
             "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
             "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvt 0.25 0.75\n"
             "usemtl olive\nf 1/1 2/2 3/3\n"
             "usemtl sand\nf 1/1 3/3 4/4\n"
             "f 1/5 3/3 4/4\n");
  const Mesh m = load_mesh(dir / "quad.obj");
  REQUIRE(m.triangle_count() == 3);
  CHECK(m.materials == std::vector<std::string>{"olive", "sand"});
  CHECK(m.triangle_material == std::vector<std::uint32_t>{0, 1, 1});
  // Five distinct (v, vt) pairs: v1 appears with vt1 and with vt5, every other v once.
  CHECK(m.positions_m.size() == 5);
  REQUIRE(m.texcoords.size() == 5);
  CHECK(at(m, 0, 1) == std::array<float, 3>{1, 0, 0});
  CHECK(at(m, 1, 2) == std::array<float, 3>{0, 1, 0});
  // Triangles 0 and 1 share the (v1, vt1) vertex and (v3, vt3); triangle 2 has its own v1.
  CHECK(m.triangles[0][0] == m.triangles[1][0]);
  CHECK(m.triangles[0][2] == m.triangles[1][1]);
  CHECK(m.triangles[2][0] != m.triangles[1][0]);
  CHECK(m.positions_m[m.triangles[2][0]] == std::array<float, 3>{0, 0, 0});
  CHECK(m.texcoords[m.triangles[2][0]] == std::array<float, 2>{0.25F, 0.75F});
  CHECK(m.texcoords[m.triangles[0][2]] == std::array<float, 2>{1.0F, 1.0F});
  // texcoord_at at the barycentres (1/3, 1/3) of triangle 0: the mean of (0,0), (1,0), (1,1);
  // 1e-6 covers float rounding of the weights.
  const auto uv = texcoord_at(m, 0, 1.0F / 3.0F, 1.0F / 3.0F);
  CHECK(uv[0] == doctest::Approx(2.0 / 3.0).epsilon(1e-6));
  CHECK(uv[1] == doctest::Approx(1.0 / 3.0).epsilon(1e-6));
}

TEST_CASE("OBJ: usemtl names are kept without a material library, and no vt means no texcoords") {
  const rv::test::TempDir dir("geometry-obj-nomtl");
  write_text(dir / "tri.obj",
             "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nusemtl green\nf 1 2 3\nusemtl tan\nf 1 3 4\n");
  const Mesh m = load_mesh(dir / "tri.obj");
  CHECK(m.materials == std::vector<std::string>{"green", "tan"});
  CHECK(m.triangle_material == std::vector<std::uint32_t>{0, 1});
  CHECK(m.positions_m.size() == 4);
  CHECK(m.texcoords.empty());
}

Mesh two_material_mesh(bool with_uv) {
  Mesh m;
  m.positions_m = {
      {0.0F, 0.0F, 0.0F}, {1.5F, -0.25F, 1e-7F}, {0.1F, 2.0F, 3.0F}, {-4.0F, 0.3F, 2.5F}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 3, 2}};
  m.triangle_material = {1, 0, 1};
  m.materials = {"hull", "olive drab 34087"};
  if (with_uv)
    m.texcoords = {{0.0F, 0.0F}, {1.0F, 0.125F}, {0.3F, 0.7F}, {-0.5F, 2.0F}};
  return m;
}

void check_same(const Mesh& a, const Mesh& b) {
  CHECK(a.positions_m == b.positions_m);
  CHECK(a.triangles == b.triangles);
  CHECK(a.texcoords == b.texcoords);
  CHECK(a.triangle_material == b.triangle_material);
  CHECK(a.materials == b.materials);
}

TEST_CASE("binary PLY round trip is exact, materials and texture coordinates included") {
  const rv::test::TempDir dir("geometry-ply");
  for (const bool uv : {true, false}) {
    const Mesh m = two_material_mesh(uv);
    write_ply_binary(dir / "m.ply", m);
    check_same(load_mesh(dir / "m.ply"), m);
  }
  // Nothing but the file itself is left behind (the write is atomic via a temporary).
  CHECK(rv::test::entries(dir) == std::vector<std::string>{"m.ply"});
}

TEST_CASE("binary PLY writer refuses invalid meshes and unwritable material names") {
  const rv::test::TempDir dir("geometry-ply-bad");
  Mesh m = two_material_mesh(true);
  m.materials[1] = "two\nlines";
  CHECK(error_of([&] { write_ply_binary(dir / "m.ply", m); }).find("material") !=
        std::string::npos);
  m = two_material_mesh(true);
  m.triangles[2][1] = 9;
  CHECK(error_of([&] { write_ply_binary(dir / "m.ply", m); }).find("out of range") !=
        std::string::npos);
  CHECK(rv::test::entries(dir).empty());
}

TEST_CASE("a truncated RenderView PLY is an error naming the file") {
  const rv::test::TempDir dir("geometry-ply-trunc");
  write_ply_binary(dir / "m.ply", two_material_mesh(true));
  std::filesystem::resize_file(dir / "m.ply", std::filesystem::file_size(dir / "m.ply") - 5);
  const std::string e = error_of([&] { (void)load_mesh(dir / "m.ply"); });
  CHECK(e.find("m.ply") != std::string::npos);
  CHECK(e.find("truncated") != std::string::npos);
}

TEST_CASE("ASCII PLY through assimp: a quad face triangulated, vertices kept as indexed") {
  const rv::test::TempDir dir("geometry-ply-ascii");
  write_text(
      dir / "quad.ply",
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n2 0 0\n2 1 0\n0 1 0\n4 0 1 2 3\n");
  const Mesh m = load_mesh(dir / "quad.ply");
  CHECK(m.triangle_count() == 2);
  CHECK(m.positions_m.size() == 4);
  CHECK(m.texcoords.empty());
  CHECK(m.materials.size() == 1);
  // Area 2 m² (exact in float); signed volume 0 for a flat open surface.
  CHECK(triangle_area_m2(m, 0) + triangle_area_m2(m, 1) == doctest::Approx(2.0).epsilon(1e-12));
}

TEST_CASE("binary PLY from elsewhere (no RenderView marker) goes through assimp") {
  const rv::test::TempDir dir("geometry-ply-other");
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 2, 0};
  bytes.append(reinterpret_cast<const char*>(v), sizeof v);
  bytes.push_back(3);
  const std::int32_t f[3] = {0, 1, 2};
  bytes.append(reinterpret_cast<const char*>(f), sizeof f);
  write_text(dir / "tri.ply", bytes);
  const Mesh m = load_mesh(dir / "tri.ply");
  REQUIRE(m.triangle_count() == 1);
  CHECK(at(m, 0, 2) == std::array<float, 3>{0, 2, 0});
  CHECK(triangle_area_m2(m, 0) == 1.0);  // exact: legs 1 m and 2 m
}

TEST_CASE(
    "glTF: node transform applied, then (+y up, +z front, +x left) into (x fwd, y left, z up)") {
  const rv::test::TempDir dir("geometry-gltf");
  // One triangle (0,0,0), (1,0,0), (0,1,0) in glTF coordinates with TEXCOORD_0 (0,0), (1,0),
  // (0,1) and uint16 indices 0 1 2, in one base64 buffer (36 + 24 + 8 bytes), under a node
  // translated 2 m along glTF +z (forward).
  write_text(dir / "tri.gltf", R"({
  "asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"mesh": 0, "translation": [0, 0, 2]}],
  "materials": [{"name": "paint"}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
  "buffers": [{"byteLength": 68, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAABAAIAAAA="}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                  {"buffer": 0, "byteOffset": 60, "byteLength": 6}],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
    {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}]
})");
  const Mesh m = load_mesh(dir / "tri.gltf");
  REQUIRE(m.triangle_count() == 1);
  CHECK(m.materials == std::vector<std::string>{"paint"});
  // glTF (x, y, z) + (0, 0, 2) → vehicle (z, x, y): exact in float.
  CHECK(at(m, 0, 0) == std::array<float, 3>{2, 0, 0});
  CHECK(at(m, 0, 1) == std::array<float, 3>{2, 1, 0});
  CHECK(at(m, 0, 2) == std::array<float, 3>{2, 0, 1});
  REQUIRE(m.texcoords.size() == 3);
  // assimp turns glTF's top-left texture origin into the bottom-left one (v' = 1 − v), the
  // convention CoatingMap uses, so glTF's (0, 1) arrives as (0, 0) and (0, 0) as (0, 1).
  CHECK(m.texcoords[m.triangles[0][0]] == std::array<float, 2>{0, 1});
  CHECK(m.texcoords[m.triangles[0][2]] == std::array<float, 2>{0, 0});
}

TEST_CASE("loading errors name the file") {
  const rv::test::TempDir dir("geometry-errors");
  const auto check_error = [](const std::filesystem::path& p, const std::string& what) {
    const std::string e = error_of([&] { (void)load_mesh(p); });
    CAPTURE(e);
    CHECK(e.find(p.string()) != std::string::npos);
    CHECK(e.find(what) != std::string::npos);
  };
  check_error(dir / "missing.obj", "cannot read");
  write_text(dir / "model.stl", "solid x\nendsolid x\n");
  check_error(dir / "model.stl", "unknown mesh format");
  write_text(dir / "empty.obj", "");
  check_error(dir / "empty.obj", "empty");
  write_text(
      dir / "nan.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n");
  check_error(dir / "nan.ply", "non-finite");
  write_text(dir / "range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  check_error(dir / "range.obj", "index out of range");
  // Our own PLY reader: the third index of the last face (8 bytes before the end) set to 99.
  write_ply_binary(dir / "range.ply", two_material_mesh(false));
  {
    std::fstream f(dir / "range.ply", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-8, std::ios::end);
    const std::uint32_t bad = 99;
    f.write(reinterpret_cast<const char*>(&bad), 4);
  }
  check_error(dir / "range.ply", "index out of range");
  write_text(dir / "lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n");
  check_error(dir / "lines.obj", "no triangles");
}

TEST_CASE("texcoord_at refuses meshes without texture coordinates and bad triangles") {
  Mesh m = two_material_mesh(false);
  CHECK(error_of([&] { (void)texcoord_at(m, 0, 0.1F, 0.1F); }).find("texture") !=
        std::string::npos);
  m = two_material_mesh(true);
  CHECK(error_of([&] { (void)texcoord_at(m, 3, 0.1F, 0.1F); }).find("out of range") !=
        std::string::npos);
  CHECK(error_of([&] { (void)texcoord_at(m, 0, NAN, 0.1F); }).find("non-finite") !=
        std::string::npos);
  const auto uv = texcoord_at(m, 2, 1.0F, 0.0F);  // vertex 1 of triangle {1, 3, 2} is vertex 3
  CHECK(uv == std::array<float, 2>{-0.5F, 2.0F});
}

}  // namespace
}  // namespace rv::geometry
