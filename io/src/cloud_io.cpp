#include "symskel/io/cloud_io.h"

#include "symskel/core/error.h"
#include "symskel/io/memory_limit.h"
#include "symskel/io/parsing.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <string_view>

namespace symskel::io {

namespace {

using parsing::excerpt;
using parsing::fail;
using parsing::failAtByte;
using parsing::LineReader;
using parsing::PlyData;
using parsing::PlyElement;

/// Vertices (with their attributes) and triangles; a point cloud is a mesh without triangles.
struct Mesh {
  core::PointCloud vertices;
  std::vector<std::array<int, 3>> triangles;
};

/// Fan triangulation of a convex polygon of 0-based vertex indices.
void addPolygon(Mesh& mesh, const std::vector<int>& polygon) {
  for (std::size_t k = 2; k < polygon.size(); ++k) mesh.triangles.push_back({polygon[0], polygon[k - 1], polygon[k]});
}

std::uint8_t colorByte(double value, bool unitRange) {
  const double scaled = unitRange ? value * 255.0 : value;
  if (!(scaled > 0)) return 0;  // also NaN
  return static_cast<std::uint8_t>(std::lround(std::min(scaled, 255.0)));
}

/// Merges the repeated corners of STL triangles: identical coordinates are one vertex.
class VertexMerger {
 public:
  explicit VertexMerger(Mesh& mesh) : m_mesh(mesh) {}
  int index(const core::Vec3& p) {
    const auto [it, inserted] = m_index.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(m_index.size()));
    if (inserted) m_mesh.vertices.points.push_back(p);
    return it->second;
  }

 private:
  Mesh& m_mesh;
  std::map<std::array<double, 3>, int> m_index;
};

// ---- mesh to cloud ----------------------------------------------------------------------------------------

/// Area-weighted uniform samples on the triangles (seeded); normals and colours interpolated from the
/// vertices when they have them, else the face normal.
core::PointCloud sampleSurface(const Mesh& mesh, const CloudReadOptions& options, const std::string& file) {
  if (options.meshSamples <= 0) {
    throw ParameterError("mesh samples: expected a count >= 1, found " + std::to_string(options.meshSamples));
  }
  const std::vector<core::Vec3>& v = mesh.vertices.points;
  std::vector<double> cumulativeArea;
  cumulativeArea.reserve(mesh.triangles.size());
  double total = 0;
  for (const auto& t : mesh.triangles) {
    total += 0.5 * (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm();
    cumulativeArea.push_back(total);
  }
  if (!(total > 0)) fail(file, "the faces have zero total area, so the mesh cannot be sampled");

  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  core::PointCloud cloud;
  const auto count = static_cast<std::size_t>(options.meshSamples);
  cloud.points.reserve(count);
  cloud.normals.reserve(count);
  if (mesh.vertices.hasColors()) cloud.colors.reserve(count);
  for (std::size_t s = 0; s < count; ++s) {
    const auto found = std::upper_bound(cumulativeArea.begin(), cumulativeArea.end(), unit(rng) * total);
    const auto& t = mesh.triangles[std::min<std::size_t>(found - cumulativeArea.begin(), mesh.triangles.size() - 1)];
    const double r1 = std::sqrt(unit(rng));
    const double r2 = unit(rng);
    const std::array<double, 3> w{1 - r1, r1 * (1 - r2), r1 * r2};
    cloud.points.push_back(w[0] * v[t[0]] + w[1] * v[t[1]] + w[2] * v[t[2]]);
    core::Vec3 normal = (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
    if (mesh.vertices.hasNormals()) {
      const auto& n = mesh.vertices.normals;
      const core::Vec3 blended = w[0] * n[t[0]] + w[1] * n[t[1]] + w[2] * n[t[2]];
      if (blended.norm() > 1e-12) normal = blended;
    }
    cloud.normals.push_back(normal.normalized());
    if (mesh.vertices.hasColors()) {
      std::array<std::uint8_t, 3> color{};
      for (int c = 0; c < 3; ++c) {
        const auto& k = mesh.vertices.colors;
        color[c] = colorByte(w[0] * k[t[0]][c] + w[1] * k[t[1]][c] + w[2] * k[t[2]][c], false);
      }
      cloud.colors.push_back(color);
    }
  }
  return cloud;
}

core::PointCloud toCloud(Mesh mesh, const CloudReadOptions& options, const std::string& file) {
  if (mesh.vertices.empty()) fail(file, "the file has no points");
  if (options.meshMode == MeshMode::Sample && !mesh.triangles.empty()) return sampleSurface(mesh, options, file);
  return std::move(mesh.vertices);
}

// ---- PLY ------------------------------------------------------------------------------------------------

Mesh readPly(std::string_view bytes, const std::string& file) {
  // The coordinates and normals are decoded straight from `bytes` into the points (PlyDeferral).
  const PlyData ply = parsing::parsePly(bytes, file, {"vertex", {"x", "y", "z", "nx", "ny", "nz"}});
  const PlyElement* vertex = ply.element("vertex");
  if (vertex == nullptr) fail(file, "expected a 'vertex' element in the PLY header, found none");
  Mesh mesh;
  mesh.vertices.points = ply.points(*vertex);
  const auto hasScalars = [&](std::initializer_list<std::string_view> names) {
    return std::all_of(names.begin(), names.end(), [&](std::string_view name) {
      const int p = vertex->property(name);
      return p >= 0 && !vertex->properties[p].isList;
    });
  };
  if (hasScalars({"nx", "ny", "nz"})) mesh.vertices.normals = ply.points(*vertex, "nx", "ny", "nz");
  if (hasScalars({"red", "green", "blue"})) {
    const std::array<int, 3> columns{vertex->property("red"), vertex->property("green"), vertex->property("blue")};
    mesh.vertices.colors.resize(vertex->count);
    for (int c = 0; c < 3; ++c) {
      const bool unitRange = parsing::isFloatType(vertex->properties[columns[c]].type);
      for (std::size_t i = 0; i < vertex->count; ++i) {
        mesh.vertices.colors[i][c] = colorByte(vertex->scalars[columns[c]][i], unitRange);
      }
    }
  }
  if (const PlyElement* face = ply.element("face")) {
    int list = face->property("vertex_indices");
    if (list < 0) list = face->property("vertex_index");
    if (list < 0 || !face->properties[list].isList) {
      ply.failInHeader(*face, "expected a list property 'vertex_indices' in element 'face'");
    }
    const auto& items = face->listItems[list];
    const auto& starts = face->listStarts[list];
    std::vector<int> polygon;
    for (std::size_t f = 0; f < face->count; ++f) {
      polygon.clear();
      for (std::size_t k = starts[f]; k < starts[f + 1]; ++k) {
        const double index = items[k];
        if (!(index >= 0 && index < static_cast<double>(vertex->count)) || index != std::floor(index)) {
          ply.fail(*face, f,
                   "expected vertex indices in 0 ... " + std::to_string(vertex->count - 1) + ", found " +
                       parsing::formatNumber(index));
        }
        polygon.push_back(static_cast<int>(index));
      }
      if (polygon.size() < 3) ply.fail(*face, f, "expected a face with at least 3 vertices");
      addPolygon(mesh, polygon);
    }
  }
  return mesh;
}

// ---- OFF ------------------------------------------------------------------------------------------------

/// OFF, NOFF, COFF, CNOFF/NCOFF and NOFF_SK (Cao et al.'s point clouds: `n 0 0`, then `x y z nx ny nz`). Vertex
/// lines are `x y z [nx ny nz] [r g b [a]]`; colours are 0…255, or 0…1 when written with a decimal point.
Mesh readOff(std::string_view text, const std::string& file) {
  LineReader reader(text, file, {.commas = false, .comment = '#'});
  if (!reader.next()) fail(file, "expected an OFF header, found only comments");
  const std::string_view keyword = reader.token(0);
  bool normals = false;
  bool colors = false;
  if (keyword == "NOFF_SK") {
    normals = true;
  } else if (keyword.size() >= 3 && keyword.substr(keyword.size() - 3) == "OFF") {
    for (const char c : keyword.substr(0, keyword.size() - 3)) {
      if (c == 'N' && !normals) {
        normals = true;
      } else if (c == 'C' && !colors) {
        colors = true;
      } else {
        reader.fail("expected an OFF header (OFF, NOFF, COFF, CNOFF, NOFF_SK), found " + excerpt(keyword));
      }
    }
  } else {
    reader.fail("expected an OFF header (OFF, NOFF, COFF, CNOFF, NOFF_SK), found " + excerpt(keyword));
  }
  std::size_t first = 1;  // the counts may follow the keyword on the same line
  if (reader.size() == 1) {
    if (!reader.next()) reader.fail("expected the counts 'vertices faces edges' after the header");
    first = 0;
  }
  const long long vertexCount = reader.integer(first, "the vertex count");
  const long long faceCount = reader.size() > first + 1 ? reader.integer(first + 1, "the face count") : 0;
  if (vertexCount < 0 || faceCount < 0) reader.fail("expected counts >= 0");
  parsing::checkCountFits(reader, static_cast<std::size_t>(vertexCount), 6, "vertices");  // "0 0 0\n"
  parsing::checkCountFits(reader, static_cast<std::size_t>(faceCount), 8, "faces");       // "3 0 1 2\n"

  Mesh mesh;
  core::PointCloud& cloud = mesh.vertices;
  cloud.points.reserve(vertexCount);
  const std::size_t columns = 3 + (normals ? 3 : 0) + (colors ? 3 : 0);
  for (long long i = 0; i < vertexCount; ++i) {
    if (!reader.next()) {
      reader.fail("the file ends after " + std::to_string(i) + " of " + std::to_string(vertexCount) + " vertices");
    }
    reader.expectTokens(columns, normals ? "x y z nx ny nz" : "x y z");
    cloud.points.push_back(reader.point(0, "the vertex"));
    if (normals) cloud.normals.push_back(reader.point(3, "the normal"));
    if (colors) {
      std::array<std::uint8_t, 3> color{};
      for (std::size_t c = 0; c < 3; ++c) {
        const std::size_t t = (normals ? 6 : 3) + c;
        color[c] = colorByte(reader.number(t, "the colour"), reader.token(t).find('.') != std::string_view::npos);
      }
      cloud.colors.push_back(color);
    }
  }
  std::vector<int> polygon;
  for (long long f = 0; f < faceCount; ++f) {
    if (!reader.next()) {
      reader.fail("the file ends after " + std::to_string(f) + " of " + std::to_string(faceCount) + " faces");
    }
    const long long corners = reader.integer(0, "the number of face vertices");
    if (corners < 3) reader.fail("expected a face with at least 3 vertices, found " + std::to_string(corners));
    reader.expectTokens(static_cast<std::size_t>(corners) + 1, "the face's vertex indices");
    polygon.clear();
    for (long long k = 1; k <= corners; ++k) {
      const long long index = reader.integer(k, "a vertex index");
      if (index < 0 || index >= vertexCount) {
        reader.fail("expected vertex indices in 0 ... " + std::to_string(vertexCount - 1) + ", found " +
                    std::to_string(index));
      }
      polygon.push_back(static_cast<int>(index));
    }
    addPolygon(mesh, polygon);
  }
  return mesh;
}

// ---- OBJ ------------------------------------------------------------------------------------------------

/// `vn` lines are taken as per-vertex normals when there are exactly as many as `v` lines (point clouds
/// written as v/vn pairs); otherwise they belong to faces and are dropped.
Mesh readObj(std::string_view text, const std::string& file) {
  parsing::ObjData obj = parsing::parseObj(text, file);
  Mesh mesh;
  mesh.vertices.points = std::move(obj.vertices);
  mesh.vertices.colors = std::move(obj.colors);
  if (obj.normals.size() == mesh.vertices.points.size()) mesh.vertices.normals = std::move(obj.normals);
  for (const auto& face : obj.faces) addPolygon(mesh, face);
  return mesh;
}

// ---- STL ------------------------------------------------------------------------------------------------

// Binary STL and PCD are little-endian and read by memcpy (PLY, which has both orders, is byte-swapped).
static_assert(std::endian::native == std::endian::little, "the binary STL and PCD readers assume a little-endian host");

/// Binary STL if the size is exactly 84 + 50·n for the n at byte 80, else ascii (`solid` … `endsolid`).
/// Corners with identical coordinates become one vertex.
Mesh readStl(std::string_view bytes, const std::string& file) {
  Mesh mesh;
  VertexMerger merger(mesh);
  std::uint32_t triangles = 0;
  if (bytes.size() >= 84) std::memcpy(&triangles, bytes.data() + 80, 4);
  const bool binary = bytes.size() >= 84 && bytes.size() == 84 + 50 * static_cast<std::size_t>(triangles);
  if (binary) {
    for (std::size_t t = 0; t < triangles; ++t) {
      const std::size_t at = 84 + 50 * t;
      std::vector<int> corners;
      for (std::size_t c = 0; c < 3; ++c) {
        std::array<float, 3> xyz{};
        std::memcpy(xyz.data(), bytes.data() + at + 12 + 12 * c, 12);
        const core::Vec3 p(xyz[0], xyz[1], xyz[2]);
        if (!p.allFinite()) failAtByte(file, at, "triangle " + std::to_string(t) + ": expected finite coordinates");
        corners.push_back(merger.index(p));
      }
      addPolygon(mesh, corners);
    }
    return mesh;
  }
  LineReader reader(bytes, file);
  if (!reader.next() || reader.token(0) != "solid") {
    if (bytes.size() >= 84) {
      failAtByte(file, 80,
                 "a binary STL header declares " + std::to_string(triangles) + " triangles (" +
                     std::to_string(84 + 50 * static_cast<std::size_t>(triangles)) + " bytes), but the file has " +
                     std::to_string(bytes.size()) + " bytes; it does not start with 'solid' either");
    }
    fail(file, "expected an ascii STL ('solid ...') or a binary STL of 84 + 50 n bytes, found " +
                   std::to_string(bytes.size()) + " bytes");
  }
  std::vector<int> corners;
  bool inFacet = false;
  while (reader.next()) {
    const std::string_view keyword = reader.token(0);
    if (keyword == "facet") {
      corners.clear();
      inFacet = true;
    } else if (keyword == "vertex") {
      if (!inFacet) reader.fail("expected 'vertex' inside a 'facet'");
      reader.expectTokens(4, "vertex x y z");
      corners.push_back(merger.index(reader.point(1, "the vertex")));
    } else if (keyword == "endfacet") {
      if (corners.size() < 3) reader.fail("expected 3 vertices in the facet, found " + std::to_string(corners.size()));
      addPolygon(mesh, corners);
      inFacet = false;
    } else if (keyword != "outer" && keyword != "endloop" && keyword != "endsolid" && keyword != "solid") {
      reader.fail("expected an ascii STL statement (facet, outer loop, vertex, endloop, endfacet), found " +
                  excerpt(keyword));
    }
  }
  if (inFacet) reader.fail("the file ends inside a facet");
  return mesh;
}

// ---- XYZ / PTS / TXT / CSV --------------------------------------------------------------------------------

/// Rows of numbers separated by whitespace or commas; the first three columns are x y z, further columns are
/// allowed. Columns 4–6 are taken as normals only if every row has them and every one is a unit vector
/// (| |n| − 1 | ≤ kUnitTolerance), so that colours or intensities are never mistaken for normals. Line 1 may
/// be a header of text (`x,y,z`) or a count of points (PTS); a count must match the rows.
core::PointCloud readTable(std::string_view text, const std::string& file) {
  constexpr double kUnitTolerance = 0.05;
  LineReader reader(text, file, {.commas = true, .comment = '\0'});
  core::PointCloud cloud;
  std::optional<long long> declaredCount;
  std::size_t countLine = 0;
  bool unitNormals = true;
  bool first = true;
  while (reader.next()) {
    if (first) {
      first = false;
      if (reader.size() == 1 && parsing::toInteger(reader.token(0))) {
        declaredCount = *parsing::toInteger(reader.token(0));
        countLine = reader.line();
        if (*declaredCount < 0) reader.fail("expected a point count >= 0, found " + excerpt(reader.token(0)));
        parsing::checkCountFits(reader, static_cast<std::size_t>(*declaredCount), 6, "points");
        continue;
      }
      if (!parsing::toDouble(reader.token(0))) continue;  // a header line of column names
    }
    reader.expectTokens(3, "x y z");
    cloud.points.push_back(reader.point(0, "the point"));
    if (!unitNormals) continue;
    std::array<std::optional<double>, 3> n{};
    for (std::size_t c = 0; c < 3 && reader.size() >= 6; ++c) n[c] = parsing::toDouble(reader.token(3 + c));
    if (!n[0] || !n[1] || !n[2]) {
      unitNormals = false;
      continue;
    }
    const core::Vec3 normal(*n[0], *n[1], *n[2]);
    unitNormals = normal.allFinite() && std::abs(normal.norm() - 1.0) <= kUnitTolerance;
    if (unitNormals) cloud.normals.push_back(normal);
  }
  if (declaredCount && static_cast<std::size_t>(*declaredCount) != cloud.size()) {
    parsing::failAtLine(file, countLine,
                        "the count line declares " + std::to_string(*declaredCount) + " points, but the file has " +
                            std::to_string(cloud.size()));
  }
  if (!unitNormals) cloud.normals.clear();
  return cloud;
}

// ---- PCD ------------------------------------------------------------------------------------------------

struct PcdField {
  std::string name;
  std::size_t size = 4;
  char type = 'F';
  std::size_t count = 1;
  std::size_t offset = 0;  ///< bytes from the start of a binary record
  std::size_t column = 0;  ///< first token of an ascii row
};

double pcdValue(const char* data, const PcdField& field) {
  const auto load = [data](auto value) {
    std::memcpy(&value, data, sizeof(value));
    return static_cast<double>(value);
  };
  switch (field.type) {
    case 'F':
      return field.size == 8 ? load(double{}) : load(float{});
    case 'I':
      return field.size == 1   ? load(std::int8_t{})
             : field.size == 2 ? load(std::int16_t{})
             : field.size == 4 ? load(std::int32_t{})
                               : load(std::int64_t{});
    default:
      return field.size == 1   ? load(std::uint8_t{})
             : field.size == 2 ? load(std::uint16_t{})
             : field.size == 4 ? load(std::uint32_t{})
                               : load(std::uint64_t{});
  }
}

/// A packed PCL colour (0x00RRGGBB in the bits of a float or uint32).
std::array<std::uint8_t, 3> unpackRgb(std::uint32_t bits) {
  return {static_cast<std::uint8_t>((bits >> 16) & 0xff), static_cast<std::uint8_t>((bits >> 8) & 0xff),
          static_cast<std::uint8_t>(bits & 0xff)};
}

/// PCL's PCD v0.7 (ascii and binary): fields x y z required, normal_x normal_y normal_z and rgb/rgba kept,
/// other fields skipped by their SIZE × COUNT.
core::PointCloud readPcd(std::string_view bytes, const std::string& file) {
  LineReader reader(bytes, file, {.commas = false, .comment = '#'});
  std::vector<PcdField> fields;
  std::optional<long long> points;
  long long width = -1;
  long long height = 1;
  std::string data;
  std::size_t dataLine = 0;
  while (data.empty() && reader.next()) {
    const std::string_view key = reader.token(0);
    const auto perField = [&](auto&& apply) {
      if (reader.size() != fields.size() + 1) {
        reader.fail("expected " + std::to_string(fields.size()) + " values (one per field), found " +
                    std::to_string(reader.size() - 1));
      }
      for (std::size_t f = 0; f < fields.size(); ++f) apply(fields[f], reader.token(f + 1));
    };
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS" || key == "COLUMNS") {
      fields.clear();
      for (std::size_t t = 1; t < reader.size(); ++t) fields.push_back({.name = std::string(reader.token(t))});
    } else if (key == "SIZE") {
      perField([&](PcdField& f, std::string_view t) {
        const std::optional<long long> size = parsing::toInteger(t);
        if (!size || (*size != 1 && *size != 2 && *size != 4 && *size != 8)) {
          reader.fail("expected a SIZE of 1, 2, 4 or 8, found " + excerpt(t));
        }
        f.size = static_cast<std::size_t>(*size);
      });
    } else if (key == "TYPE") {
      perField([&](PcdField& f, std::string_view t) {
        if (t != "F" && t != "I" && t != "U") reader.fail("expected a TYPE of F, I or U, found " + excerpt(t));
        f.type = t[0];
      });
    } else if (key == "COUNT") {
      perField([&](PcdField& f, std::string_view t) {
        const std::optional<long long> count = parsing::toInteger(t);
        if (!count || *count < 1 || *count > 1'000'000) reader.fail("expected a COUNT >= 1, found " + excerpt(t));
        f.count = static_cast<std::size_t>(*count);
      });
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      reader.expectTokens(2, std::string(key) + " N");
      const long long n = reader.integer(1, key);
      if (n < 0) reader.fail("expected " + std::string(key) + " >= 0, found " + std::to_string(n));
      if (key == "WIDTH") {
        width = n;
      } else if (key == "HEIGHT") {
        height = n;
      } else {
        points = n;
      }
    } else if (key == "DATA") {
      reader.expectTokens(2, "DATA ascii|binary");
      data = std::string(reader.token(1));
      dataLine = reader.line();
    } else {
      reader.fail(
          "expected a PCD header line (VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, "
          "POINTS, DATA), found " +
          excerpt(key));
    }
  }
  if (data.empty()) reader.fail("the header has no DATA line");
  if (data == "binary_compressed") {
    parsing::failAtLine(file, dataLine, "binary_compressed PCD data is not supported (save it as ascii or binary)");
  }
  if (data != "ascii" && data != "binary") {
    parsing::failAtLine(file, dataLine, "expected DATA ascii or binary, found " + excerpt(data));
  }
  std::size_t recordSize = 0;
  std::size_t columns = 0;
  for (PcdField& f : fields) {
    if (f.type == 'F' && f.size != 4 && f.size != 8) {
      parsing::failAtLine(file, dataLine, "field '" + f.name + "': expected SIZE 4 or 8 for TYPE F");
    }
    f.offset = recordSize;
    f.column = columns;
    recordSize += f.size * f.count;
    columns += f.count;
  }
  const auto find = [&](std::string_view name) -> const PcdField* {
    for (const PcdField& f : fields) {
      if (f.name == name) return &f;
    }
    return nullptr;
  };
  const std::array<const PcdField*, 3> xyz{find("x"), find("y"), find("z")};
  const std::array<const PcdField*, 3> nxyz{find("normal_x"), find("normal_y"), find("normal_z")};
  const PcdField* rgb = find("rgb") != nullptr ? find("rgb") : find("rgba");
  if (!xyz[0] || !xyz[1] || !xyz[2]) parsing::failAtLine(file, dataLine, "expected FIELDS x y z in the header");
  if (!points && width < 0) parsing::failAtLine(file, dataLine, "expected POINTS or WIDTH in the header");
  if (!points && height > 0 && width > std::numeric_limits<long long>::max() / height) {
    parsing::failAtLine(
        file, dataLine,
        "WIDTH " + std::to_string(width) + " × HEIGHT " + std::to_string(height) + " points is too many");
  }
  const long long count = points ? *points : width * height;
  const bool hasNormals = nxyz[0] && nxyz[1] && nxyz[2];

  core::PointCloud cloud;
  // A packed colour: the bits of a float (0x00RRGGBB), or an integer of 32 bits (signed ones as their two's
  // complement). A value no float or 32-bit integer can hold is refused (converting it would be undefined).
  const auto rgbFromValue = [](double value, const PcdField& f) -> std::optional<std::array<std::uint8_t, 3>> {
    if (f.type == 'F' && f.size == 4) {
      if (std::isfinite(value) && std::abs(value) > std::numeric_limits<float>::max()) return std::nullopt;
      return unpackRgb(std::bit_cast<std::uint32_t>(static_cast<float>(value)));
    }
    if (!(value >= -2147483648.0 && value <= 4294967295.0)) return std::nullopt;
    return unpackRgb(static_cast<std::uint32_t>(static_cast<std::int64_t>(value)));
  };
  if (data == "ascii") {
    parsing::checkCountFits(reader, static_cast<std::size_t>(count), 2 * columns, "points");
    cloud.points.reserve(count);
    for (long long i = 0; i < count; ++i) {
      if (!reader.next()) {
        reader.fail("the file ends after " + std::to_string(i) + " of " + std::to_string(count) + " points");
      }
      reader.expectTokens(columns, "one value per field");
      const auto at = [&](const PcdField* f) { return reader.number(f->column, "field '" + f->name + "'"); };
      const core::Vec3 p(at(xyz[0]), at(xyz[1]), at(xyz[2]));
      cloud.points.push_back(p);
      if (hasNormals) cloud.normals.emplace_back(at(nxyz[0]), at(nxyz[1]), at(nxyz[2]));
      if (rgb != nullptr) {
        const std::string_view token = reader.token(rgb->column);
        // Packed colours are written as floats (bits of 0x00RRGGBB) or as integers.
        const std::optional<double> value = parsing::toDouble(token);
        const auto colour = value ? rgbFromValue(*value, *rgb) : std::nullopt;
        if (!colour) {
          reader.fail("expected a packed colour for field '" + rgb->name +
                      "' (a float, or an integer from -2147483648 to 4294967295), found " + excerpt(token));
        }
        cloud.colors.push_back(*colour);
      }
    }
    return cloud;
  }
  const std::size_t start = reader.endOffset();
  const std::size_t remaining = bytes.size() - start;
  if (recordSize == 0 || static_cast<std::size_t>(count) > remaining / recordSize) {
    failAtByte(file, start,
               "the header declares " + std::to_string(count) + " points of " + std::to_string(recordSize) +
                   " bytes, but only " + std::to_string(remaining) + " bytes follow");
  }
  cloud.points.reserve(count);
  for (long long i = 0; i < count; ++i) {
    const std::size_t recordStart = start + static_cast<std::size_t>(i) * recordSize;
    const char* record = bytes.data() + recordStart;
    const auto at = [&](const PcdField* f) { return pcdValue(record + f->offset, *f); };
    const core::Vec3 p(at(xyz[0]), at(xyz[1]), at(xyz[2]));
    if (!p.allFinite()) {
      failAtByte(file, recordStart, "point " + std::to_string(i) + ": expected finite coordinates");
    }
    cloud.points.push_back(p);
    if (hasNormals) {
      const core::Vec3 n(at(nxyz[0]), at(nxyz[1]), at(nxyz[2]));
      if (!n.allFinite()) {
        failAtByte(file, recordStart, "point " + std::to_string(i) + ": expected a finite normal");
      }
      cloud.normals.push_back(n);
    }
    if (rgb != nullptr) {
      std::uint32_t bits = 0;
      std::memcpy(&bits, record + rgb->offset, std::min<std::size_t>(4, rgb->size));
      cloud.colors.push_back(unpackRgb(bits));
    }
  }
  return cloud;
}

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool isKnownExtension(const std::string& ext) {
  return ext == ".ply" || ext == ".off" || ext == ".obj" || ext == ".stl" || ext == ".pcd" || ext == ".xyz" ||
         ext == ".pts" || ext == ".txt" || ext == ".csv";
}

void checkExtension(const std::string& file, const std::string& ext) {
  if (!isKnownExtension(ext)) {
    fail(file, "unknown point cloud extension " + excerpt(ext) +
                   " (supported: .ply, .xyz, .pts, .txt, .csv, .pcd, .off, .obj, .stl)");
  }
}

/// Every supported format as a mesh (clouds without triangles), by the extension of `file`.
Mesh parseMesh(std::string_view bytes, const std::string& file) {
  const std::string ext = lowerExtension(file);
  checkExtension(file, ext);
  if (bytes.empty()) fail(file, "the file is empty");
  Mesh mesh;
  if (ext == ".ply") {
    mesh = readPly(bytes, file);
  } else if (ext == ".off") {
    mesh = readOff(bytes, file);
  } else if (ext == ".obj") {
    mesh = readObj(bytes, file);
  } else if (ext == ".stl") {
    mesh = readStl(bytes, file);
  } else if (ext == ".pcd") {
    mesh.vertices = readPcd(bytes, file);
  } else {
    mesh.vertices = readTable(bytes, file);
  }
  if (mesh.vertices.empty()) fail(file, "the file has no points");
  return mesh;
}

/// Memory for loading, per byte of the file: the file itself and the cloud decoded from it (24 bytes per 12-byte
/// binary point, 48 with normals). A PLY passes through its parsed properties first (a double per value, as many
/// bytes again as the cloud): 5 × its size, an upper bound on the peaks measured (docs/cli.md: Large inputs).
constexpr double kLoadBytesPerFileByte = 3.0;
constexpr double kLoadBytesPerPlyByte = 5.0;

/// `memoryLimit`: the loading memory is checked against it (0: not), after the file's first bytes were seen to be
/// of its format.
Mesh readMesh(const std::filesystem::path& path, std::uint64_t memoryLimit = 0) {
  const std::string file = path.string();
  const std::string ext = lowerExtension(path);
  checkExtension(file, ext);  // before reading: an unknown format is not read at all
  // A file that is not of its format is refused from its first 4 kB, not after reading it whole: PLY by its magic,
  // the text formats by a NUL byte (binary PCD and STL have neither a magic nor text to check).
  parsing::ReadLimits limits;
  limits.kind = "point cloud";
  limits.memoryPerByte = kLoadBytesPerFileByte;
  limits.memoryLimit = memoryLimit;
  if (ext == ".ply") {
    limits.memoryPerByte = kLoadBytesPerPlyByte;
    limits.magic = "ply";
    limits.magicWhat = "expected 'ply' on the first line";
  } else {
    limits.text = ext != ".pcd" && ext != ".stl";
  }
  return parseMesh(parsing::readWholeFile(path, limits), file);
}

}  // namespace

core::PointCloud readPointCloud(const std::filesystem::path& path, const CloudReadOptions& options,
                                std::vector<std::array<int, 3>>* triangles) {
  Mesh mesh = readMesh(path, options.memoryLimit);
  if (triangles != nullptr) {
    triangles->clear();
    if (options.meshMode == MeshMode::Vertices) triangles->swap(mesh.triangles);
  }
  return toCloud(std::move(mesh), options, path.string());
}

TriangleMesh readTriangleMesh(const std::filesystem::path& path) {
  Mesh mesh = readMesh(path);
  return {std::move(mesh.vertices), std::move(mesh.triangles)};
}

core::PointCloud parsePointCloud(std::string_view bytes, const std::string& name, const CloudReadOptions& options) {
  return toCloud(parseMesh(bytes, name), options, name);
}

TriangleMesh parseTriangleMesh(std::string_view bytes, const std::string& name) {
  Mesh mesh = parseMesh(bytes, name);
  return {std::move(mesh.vertices), std::move(mesh.triangles)};
}

}  // namespace symskel::io
