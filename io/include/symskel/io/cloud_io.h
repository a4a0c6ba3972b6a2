// Reading point clouds and meshes (sampled to points or used by their vertices).
#pragma once

#include "symskel/core/types.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace symskel::io {

/// What to do with a file that has faces (a mesh).
enum class MeshMode {
  Vertices,  ///< use the mesh's vertices as the point cloud (default: keeps vertex indices, e.g. for TOSCA maps)
  Sample,    ///< area-weighted random samples on the faces (seeded)
};

struct CloudReadOptions {
  MeshMode meshMode = MeshMode::Vertices;
  int meshSamples = 20000;  ///< number of samples in Sample mode
  std::uint64_t seed = 1;   ///< seed of the area-weighted sampling
  /// Bytes the reader may use (0: no check), e.g. io::availableMemory(): a file whose contents and decoded points
  /// (about 3 × its size: the file is read whole, and a point of 12 bytes in binary PLY takes 24 decoded, 48 with
  /// normals) would not fit is refused with an InputError before it is read.
  std::uint64_t memoryLimit = 0;
};

/// Reads a cloud by extension: .ply (ascii, binary little/big endian), .xyz/.pts/.txt/.csv, .pcd (ascii,
/// binary), .off (OFF, NOFF, NOFF_SK, COFF; with faces = mesh), .obj (vertices; with faces = mesh), .stl
/// (mesh). Normals and colours are kept when present. In .xyz/.pts/.txt/.csv (whitespace or commas) columns
/// 1–3 are x y z; columns 4–6 are normals only if every row has them and each is a unit vector (±0.05); line 1
/// may be a text header or a point count (which must match). Throws InputError "FILE:LINE: what was expected" (or
/// "FILE: byte N: ...") for anything malformed, NaN/inf coordinates, empty files, lying counts, fewer than
/// one point.
/// With `triangles`, a mesh's faces (fan-triangulated, 0-based indices of the returned points) go there in Vertices
/// mode; it is emptied otherwise and for point formats.
[[nodiscard]] core::PointCloud readPointCloud(const std::filesystem::path& path, const CloudReadOptions& options = {},
                                              std::vector<std::array<int, 3>>* triangles = nullptr);

/// The vertices exactly as readPointCloud reads them in Vertices mode (same indices) and the faces,
/// fan-triangulated, as 0-based vertex indices; no triangles for point formats and meshes without faces.
struct TriangleMesh {
  core::PointCloud vertices;
  std::vector<std::array<int, 3>> triangles;
};
[[nodiscard]] TriangleMesh readTriangleMesh(const std::filesystem::path& path);

/// readPointCloud and readTriangleMesh on the bytes of a file already in memory: the extension of `name` gives
/// the format and messages name `name` as the file.
[[nodiscard]] core::PointCloud parsePointCloud(std::string_view bytes, const std::string& name,
                                               const CloudReadOptions& options = {});
[[nodiscard]] TriangleMesh parseTriangleMesh(std::string_view bytes, const std::string& name);

}  // namespace symskel::io
