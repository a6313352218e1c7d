// Binary PLY in RenderView's layout: the writer (write_ply_binary) and its exact reader.
// PLY itself: Turk, "The PLY polygon file format" (1994); the layout is in mesh_io.hpp and
// docs/formats/meshes.md.
#include "ply_binary.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rv/core/atomic_file.hpp"
#include "rv/core/error.hpp"
#include "rv/geometry/mesh_checks.hpp"
#include "rv/geometry/mesh_io.hpp"

namespace rv::geometry {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the PLY writer and reader copy little-endian values byte for byte");

constexpr const char* kMarker = "comment RenderView mesh";

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& field,
                       const std::string& expected, const std::string& got,
                       const std::string& what) {
  throw rv::Error(
      rv::ErrorContext{.file = path.string(), .field = field, .expected = expected, .got = got},
      what);
}

template <typename T>
void append(std::string& out, const T& value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

void write_ply_binary(const std::filesystem::path& path, const Mesh& mesh) {
  validate_mesh(mesh, path.string());
  for (std::size_t m = 0; m < mesh.materials.size(); ++m) {
    const std::string& name = mesh.materials[m];
    if (name.empty() || name.find_first_of("\r\n") != std::string::npos)
      fail(path, "material " + std::to_string(m), "a non-empty name on one line", "'" + name + "'",
           "material name cannot be written to a PLY comment");
  }
  const bool has_uv = !mesh.texcoords.empty();
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\n" << kMarker << "\n";
  for (std::size_t m = 0; m < mesh.materials.size(); ++m)
    header << "comment material " << m << ' ' << mesh.materials[m] << '\n';
  header << "element vertex " << mesh.positions_m.size() << '\n'
         << "property float x\nproperty float y\nproperty float z\n";
  if (has_uv)
    header << "property float s\nproperty float t\n";
  header << "element face " << mesh.triangles.size() << '\n'
         << "property list uchar uint vertex_indices\nproperty uint material_index\nend_header\n";

  AtomicFile file(path);
  {
    std::ofstream out(file.temp_path(), std::ios::binary | std::ios::trunc);
    if (!out)
      fail(path, "", "a writable file", file.temp_path().string(), "cannot open for writing");
    const std::string h = header.str();
    out.write(h.data(), static_cast<std::streamsize>(h.size()));
    // Written in blocks so that a 10-million-triangle mesh needs no second full copy in memory.
    std::string block;
    constexpr std::size_t kBlock = 1U << 20;
    block.reserve(kBlock + 64);
    auto flush = [&](bool force) {
      if (block.size() >= kBlock || (force && !block.empty())) {
        out.write(block.data(), static_cast<std::streamsize>(block.size()));
        block.clear();
      }
    };
    for (std::size_t i = 0; i < mesh.positions_m.size(); ++i) {
      for (const float c : mesh.positions_m[i])
        append(block, c);
      if (has_uv)
        for (const float c : mesh.texcoords[i])
          append(block, c);
      flush(false);
    }
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      append(block, static_cast<std::uint8_t>(3));
      for (const std::uint32_t k : mesh.triangles[t])
        append(block, k);
      append(block, mesh.triangle_material[t]);
      flush(false);
    }
    flush(true);
    out.flush();
    if (!out)
      fail(path, "", "the whole mesh written", "a write error", "cannot write the PLY file");
  }
  file.commit();
}

namespace detail {

std::optional<Mesh> read_renderview_ply(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    fail(path, "", "a readable file", "cannot open", "cannot read the mesh file");
  std::string line;
  auto next_line = [&]() -> bool {
    if (!std::getline(in, line))
      return false;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    return true;
  };
  if (!next_line() || line != "ply")
    return std::nullopt;
  if (!next_line() || line != "format binary_little_endian 1.0")
    return std::nullopt;
  if (!next_line() || line != kMarker)
    return std::nullopt;

  // From here the file says it is ours: every deviation from the layout is an error, not a
  // silent hand-over to assimp (which would drop the materials).
  Mesh mesh;
  std::size_t vertices = 0, faces = 0;
  std::vector<std::string> properties;  // "vertex:x", ..., "face:list", "face:material_index"
  std::string element;
  bool end = false;
  int line_no = 3;
  auto bad_header = [&](const std::string& expected) {
    throw rv::Error(rv::ErrorContext{.file = path.string(),
                                     .line = line_no,
                                     .field = "header",
                                     .expected = expected,
                                     .got = "'" + line + "'"},
                    "malformed RenderView PLY header");
  };
  while (!end && next_line()) {
    ++line_no;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "comment") {
      std::string what;
      words >> what;
      if (what != "material")
        continue;
      std::size_t index = 0;
      if (!(words >> index) || index != mesh.materials.size())
        bad_header("comment material " + std::to_string(mesh.materials.size()) + " NAME");
      std::string name;
      std::getline(words, name);
      if (!name.empty() && name.front() == ' ')
        name.erase(0, 1);
      if (name.empty())
        bad_header("a material name");
      mesh.materials.push_back(name);
    } else if (keyword == "element") {
      std::size_t count = 0;
      if (!(words >> element >> count) || (element != "vertex" && element != "face"))
        bad_header("element vertex N or element face M");
      (element == "vertex" ? vertices : faces) = count;
    } else if (keyword == "property") {
      std::string type, name;
      words >> type;
      if (type == "list") {
        std::string count_type, index_type;
        words >> count_type >> index_type >> name;
        if (element != "face" || count_type != "uchar" || index_type != "uint" ||
            name != "vertex_indices")
          bad_header("property list uchar uint vertex_indices");
        properties.push_back("face:list");
      } else {
        words >> name;
        if (element == "face" ? (type != "uint" || name != "material_index") : type != "float")
          bad_header(element == "face" ? "property uint material_index" : "property float NAME");
        properties.push_back(element + ":" + name);
      }
    } else if (keyword == "end_header") {
      end = true;
    } else {
      bad_header("comment, element, property or end_header");
    }
  }
  const std::vector<std::string> with_uv{"vertex:x", "vertex:y",  "vertex:z",           "vertex:s",
                                         "vertex:t", "face:list", "face:material_index"};
  const std::vector<std::string> without_uv{"vertex:x", "vertex:y", "vertex:z", "face:list",
                                            "face:material_index"};
  const bool has_uv = properties == with_uv;
  if (!end || (!has_uv && properties != without_uv))
    fail(path, "header",
         "the layout write_ply_binary writes (x y z [s t]; vertex_indices material_index)",
         "another property list", "malformed RenderView PLY header");

  // Sizes are checked against the file before allocating, so a corrupt count cannot ask for
  // terabytes.
  const auto data_start = in.tellg();
  in.seekg(0, std::ios::end);
  const auto file_end = in.tellg();
  in.seekg(data_start);
  const std::size_t vertex_bytes = has_uv ? 20 : 12;
  const auto available = static_cast<std::size_t>(file_end - data_start);
  // Counts beyond what the file could hold are refused before multiplying (no overflow).
  const bool counts_fit = vertices <= available / vertex_bytes && faces <= available / 17;
  const std::size_t expected_bytes = counts_fit ? vertices * vertex_bytes + faces * 17 : 0;
  if (!counts_fit || available != expected_bytes)
    fail(path, "data",
         std::to_string(vertices) + " vertices and " + std::to_string(faces) +
             " faces after the header",
         std::to_string(available) + " bytes",
         "RenderView PLY file is truncated or has trailing data");

  std::vector<char> data(expected_bytes);
  in.read(data.data(), static_cast<std::streamsize>(data.size()));
  if (!in)
    fail(path, "data", "readable data", "a read error", "cannot read the mesh file");
  const char* p = data.data();
  mesh.positions_m.resize(vertices);
  if (has_uv)
    mesh.texcoords.resize(vertices);
  for (std::size_t i = 0; i < vertices; ++i) {
    std::memcpy(mesh.positions_m[i].data(), p, 12);
    p += 12;
    if (has_uv) {
      std::memcpy(mesh.texcoords[i].data(), p, 8);
      p += 8;
    }
  }
  mesh.triangles.resize(faces);
  mesh.triangle_material.resize(faces);
  for (std::size_t t = 0; t < faces; ++t) {
    if (static_cast<unsigned char>(*p) != 3)
      fail(path, "face " + std::to_string(t), "3 vertex indices",
           std::to_string(static_cast<unsigned char>(*p)), "RenderView PLY face is not a triangle");
    std::memcpy(mesh.triangles[t].data(), p + 1, 12);
    std::memcpy(&mesh.triangle_material[t], p + 13, 4);
    p += 17;
  }
  return mesh;
}

}  // namespace detail
}  // namespace rv::geometry
