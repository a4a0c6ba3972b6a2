#include "symskel/io/completed_cloud.h"

#include "symskel/core/error.h"
#include "symskel/io/output.h"
#include "symskel/io/parsing.h"

#include <algorithm>
#include <cctype>
#include <iomanip>
#include <ostream>
#include <string>

namespace symskel::io {

namespace {

namespace fs = std::filesystem;

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

/// x y z [nx ny nz] flag, full float precision, space separated.
/// One point per line: x y z [nx ny nz] [flag]; a negative flag writes none.
void writeRow(std::ostream& out, const core::PointCloud& cloud, std::size_t i, int flag) {
  const core::Vec3& p = cloud.points[i];
  out << static_cast<float>(p.x()) << ' ' << static_cast<float>(p.y()) << ' ' << static_cast<float>(p.z());
  if (cloud.hasNormals()) {
    const core::Vec3& n = cloud.normals[i];
    out << ' ' << static_cast<float>(n.x()) << ' ' << static_cast<float>(n.y()) << ' ' << static_cast<float>(n.z());
  }
  if (flag >= 0) out << ' ' << flag;
  out << '\n';
}

std::uint8_t flagValue(double value, const std::string& file, std::size_t row) {
  if (value != 0 && value != 1) {
    throw InputError(file + ": point " + std::to_string(row) + ": expected a synthesized flag of 0 or 1, found " +
                     parsing::formatNumber(value));
  }
  return static_cast<std::uint8_t>(value);
}

}  // namespace

void writeFlaggedCloud(const fs::path& path, const core::PointCloud& cloud,
                       const std::vector<std::uint8_t>& synthesized, const std::vector<fs::path>& protectedInputs,
                       XyzLayout xyz, OutputGroup* group) {
  if (synthesized.size() != cloud.size()) {
    throw OutputError(path.string() + ": cannot write: " + std::to_string(synthesized.size()) +
                      " synthesized flags for " + std::to_string(cloud.size()) + " points");
  }
  if (cloud.hasNormals() && cloud.normals.size() != cloud.size()) {
    throw OutputError(path.string() + ": cannot write: " + std::to_string(cloud.normals.size()) + " normals for " +
                      std::to_string(cloud.size()) + " points");
  }
  const std::string ext = lowerExtension(path);
  if (ext == ".ply") {
    PointAttributes attributes;
    attributes.synthesized = synthesized;
    writePointCloudPly(path, cloud, attributes, protectedInputs, group);
    return;
  }
  if (ext != ".xyz" && ext != ".pcd") {
    throw OutputError(path.string() + ": unknown extension for a completed cloud (expected .ply, .xyz or .pcd)");
  }
  writeFileAtomically(
      path,
      [&](std::ostream& out) {
        // 9 significant digits: floats survive the text round trip exactly.
        out << std::setprecision(9);
        const bool normals = cloud.hasNormals();
        const bool plain = ext == ".xyz" && xyz == XyzLayout::Plain;
        if (plain) {
          // What every tool reads: no header, no extra column.
        } else if (ext == ".xyz") {
          out << (normals ? "x y z nx ny nz synthesized\n" : "x y z synthesized\n");
        } else {
          out << "# .PCD v0.7 - Point Cloud Data file format (written by SymSkel)\nVERSION 0.7\n"
              << (normals ? "FIELDS x y z normal_x normal_y normal_z synthesized\nSIZE 4 4 4 4 4 4 1\n"
                            "TYPE F F F F F F U\nCOUNT 1 1 1 1 1 1 1\n"
                          : "FIELDS x y z synthesized\nSIZE 4 4 4 1\nTYPE F F F U\nCOUNT 1 1 1 1\n")
              << "WIDTH " << cloud.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << cloud.size()
              << "\nDATA ascii\n";
        }
        for (std::size_t i = 0; i < cloud.size(); ++i) writeRow(out, cloud, i, plain ? -1 : synthesized[i]);
      },
      protectedInputs, group);
}

std::vector<std::uint8_t> readSynthesizedFlags(const fs::path& path) {
  const bool xyz = lowerExtension(path) == ".xyz";  // text; a PLY or PCD may be binary
  return parseSynthesizedFlags(parsing::readWholeFile(path, xyz ? parsing::textLimits() : parsing::ReadLimits{}),
                               path.string());
}

std::vector<std::uint8_t> parseSynthesizedFlags(std::string_view bytes, const std::string& file) {
  const std::string ext = lowerExtension(file);
  if (bytes.empty()) parsing::fail(file, "the file is empty");
  std::vector<std::uint8_t> flags;
  if (ext == ".ply") {
    const parsing::PlyData ply = parsing::parsePly(bytes, file);
    const parsing::PlyElement* vertex = ply.element("vertex");
    if (vertex == nullptr) parsing::fail(file, "expected a vertex element");
    const int column = vertex->property("synthesized");
    if (column < 0) return flags;
    const std::vector<double>& values = vertex->scalars[static_cast<std::size_t>(column)];
    if (values.size() != vertex->count) parsing::fail(file, "expected a scalar synthesized property");
    for (std::size_t i = 0; i < values.size(); ++i) flags.push_back(flagValue(values[i], file, i));
    return flags;
  }
  if (ext != ".xyz" && ext != ".pcd") {
    parsing::fail(file, "expected a .ply, .xyz or .pcd file for synthesized flags");
  }
  parsing::LineReader reader(bytes, file, {.commas = ext == ".xyz", .comment = ext == ".pcd" ? '#' : '\0'});
  std::size_t column = 0;
  bool found = false;
  if (ext == ".xyz") {
    if (!reader.next()) return flags;
    for (std::size_t c = 0; c < reader.size(); ++c) {
      if (reader.token(c) == "synthesized") {
        column = c;
        found = true;
      }
    }
    if (!found) return flags;
  } else {
    bool data = false;
    while (!data && reader.next()) {
      const std::string_view key = reader.token(0);
      if (key == "FIELDS") {
        for (std::size_t c = 1; c < reader.size(); ++c) {
          if (reader.token(c) == "synthesized") {
            column = c - 1;
            found = true;
          }
        }
      } else if (key == "COUNT") {
        for (std::size_t c = 1; c < reader.size(); ++c) {
          if (reader.token(c) != "1") reader.fail("expected COUNT 1 for every field of a completed cloud");
        }
      } else if (key == "DATA") {
        reader.expectTokens(2, "DATA ascii");
        if (found && reader.token(1) != "ascii")
          reader.fail("expected DATA ascii (the layout writeFlaggedCloud writes)");
        data = true;
      }
    }
    if (!found) return flags;
  }
  while (reader.next()) {
    reader.expectTokens(column + 1, "a value for every column up to synthesized");
    flags.push_back(flagValue(reader.number(column, "the synthesized flag"), file, flags.size()));
  }
  return flags;
}

}  // namespace symskel::io
