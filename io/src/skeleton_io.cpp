#include "symskel/io/skeleton_io.h"

#include "symskel/core/error.h"
#include "symskel/io/joint_skeleton.h"
#include "symskel/io/output.h"
#include "symskel/io/parsing.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>

namespace symskel::io {

namespace {

using parsing::excerpt;
using parsing::fail;
using parsing::failAtLine;
using parsing::LineReader;

/// Nodes named by integer ids and edges between ids, resolved to 0-based indices once the whole file is read
/// (an edge may name a node defined further down). Serves every format that names its nodes: .cg (ids
/// 1…n in order), SWC, TGF and .skeleton.
class IdGraph {
 public:
  IdGraph(std::string file, long long firstId) : m_file(std::move(file)), m_firstId(firstId) {}

  void addNode(const LineReader& reader, long long id, const core::Vec3& position) {
    checkId(reader, id);
    const auto [it, inserted] = m_index.try_emplace(id, m_skeleton.nodeCount());
    if (!inserted) {
      reader.fail("node id " + std::to_string(id) + " is defined twice (first on line " +
                  std::to_string(m_nodeLine[it->second]) + ")");
    }
    m_skeleton.nodes.push_back(position);
    m_nodeLine.push_back(reader.line());
  }

  void addEdge(const LineReader& reader, long long a, long long b) {
    checkId(reader, a);
    checkId(reader, b);
    if (a == b) reader.fail("self-loop: an edge from node " + std::to_string(a) + " to itself");
    m_links.push_back({a, b, reader.line()});
  }

  [[nodiscard]] int nodeCount() const { return m_skeleton.nodeCount(); }

  [[nodiscard]] core::Skeleton resolve() {
    m_skeleton.edges.reserve(m_links.size());
    for (const Link& link : m_links) {
      m_skeleton.edges.emplace_back(indexOf(link.a, link.line), indexOf(link.b, link.line));
    }
    return std::move(m_skeleton);
  }

 private:
  struct Link {
    long long a = 0;
    long long b = 0;
    std::size_t line = 0;
  };

  void checkId(const LineReader& reader, long long id) const {
    if (id >= m_firstId) return;
    if (m_firstId == 1 && id == 0) reader.fail("found node index 0, but indices are 1-based");
    reader.fail("expected a node id >= " + std::to_string(m_firstId) + ", found " + std::to_string(id));
  }

  int indexOf(long long id, std::size_t line) const {
    const auto it = m_index.find(id);
    if (it == m_index.end()) {
      failAtLine(m_file, line,
                 "node " + std::to_string(id) + " is out of range: no node has that id (the file defines " +
                     std::to_string(m_skeleton.nodeCount()) + " nodes)");
    }
    return it->second;
  }

  std::string m_file;
  long long m_firstId;
  std::unordered_map<long long, int> m_index;
  std::vector<std::size_t> m_nodeLine;
  core::Skeleton m_skeleton;
  std::vector<Link> m_links;
};

/// Cao et al.'s .cg: `# D:3 NV:n NE:m`, then `v x y z` and `e i j` (1-based).
core::Skeleton readCg(std::string_view text, const std::string& file) {
  LineReader reader(text, file);
  IdGraph graph(file, 1);
  std::optional<long long> declaredNodes;
  std::optional<long long> declaredEdges;
  std::size_t headerLine = 0;
  long long edges = 0;
  while (reader.next()) {
    const std::string_view keyword = reader.token(0);
    if (keyword.front() == '#') {
      for (std::size_t t = 0; t < reader.size(); ++t) {
        const std::string_view token = reader.token(t);
        const auto value = [&](std::string_view key) -> std::optional<long long> {
          if (token.substr(0, key.size()) != key) return std::nullopt;
          const std::optional<long long> n = parsing::toInteger(token.substr(key.size()));
          if (!n || *n < 0) reader.fail("expected " + std::string(key) + "N with N >= 0, found " + excerpt(token));
          return n;
        };
        if (const auto d = value("D:"); d && *d != 3) reader.fail("expected D:3 (3-d nodes), found " + excerpt(token));
        if (const auto n = value("NV:")) declaredNodes = n;
        if (const auto n = value("NE:")) declaredEdges = n;
      }
      if (declaredNodes || declaredEdges) headerLine = reader.line();
    } else if (keyword == "v") {
      reader.expectTokens(4, "v x y z");
      graph.addNode(reader, graph.nodeCount() + 1, reader.point(1, "the node"));
    } else if (keyword == "e") {
      reader.expectTokens(3, "e i j");
      graph.addEdge(reader, reader.integer(1, "the first node"), reader.integer(2, "the second node"));
      ++edges;
    } else {
      reader.fail("expected 'v x y z' or 'e i j', found " + excerpt(reader.text()));
    }
  }
  if (declaredNodes && *declaredNodes != graph.nodeCount()) {
    failAtLine(file, headerLine,
               "the header declares NV:" + std::to_string(*declaredNodes) + ", but the file has " +
                   std::to_string(graph.nodeCount()) + " 'v' lines");
  }
  if (declaredEdges && *declaredEdges != edges) {
    failAtLine(file, headerLine,
               "the header declares NE:" + std::to_string(*declaredEdges) + ", but the file has " +
                   std::to_string(edges) + " 'e' lines");
  }
  return graph.resolve();
}

/// OBJ polylines: `v x y z` and `l a b c ...` (each consecutive pair is an edge).
core::Skeleton readObjSkeleton(std::string_view text, const std::string& file) {
  parsing::ObjData obj = parsing::parseObj(text, file);
  if (obj.polylines.empty()) fail(file, "expected 'l' polylines for the skeleton's edges, found none");
  core::Skeleton skeleton;
  skeleton.nodes = std::move(obj.vertices);
  for (std::size_t k = 0; k < obj.polylines.size(); ++k) {
    const std::vector<int>& line = obj.polylines[k];
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i - 1] == line[i]) {
        failAtLine(file, obj.polylineLines[k],
                   "self-loop: an edge from vertex " + std::to_string(line[i] + 1) + " to itself");
      }
      skeleton.edges.emplace_back(line[i - 1], line[i]);
    }
  }
  return skeleton;
}

/// PLY with a `vertex` element (x y z) and an `edge` element (vertex1 vertex2, 0-based).
core::Skeleton readPlySkeleton(std::string_view bytes, const std::string& file) {
  const parsing::PlyData ply = parsing::parsePly(bytes, file);
  const parsing::PlyElement* vertex = ply.element("vertex");
  if (vertex == nullptr) fail(file, "expected a 'vertex' element in the PLY header, found none");
  const parsing::PlyElement* edge = ply.element("edge");
  if (edge == nullptr) fail(file, "expected an 'edge' element (vertex1 vertex2) in the PLY header, found none");
  core::Skeleton skeleton;
  skeleton.nodes = ply.points(*vertex);
  std::array<int, 2> columns{edge->property("vertex1"), edge->property("vertex2")};
  for (int c = 0; c < 2; ++c) {
    if (columns[c] < 0 || edge->properties[columns[c]].isList) {
      ply.failInHeader(*edge, "expected scalar properties 'vertex1' and 'vertex2' in element 'edge'");
    }
  }
  const double n = static_cast<double>(vertex->count);
  skeleton.edges.reserve(edge->count);
  for (std::size_t i = 0; i < edge->count; ++i) {
    const double a = edge->scalars[columns[0]][i];
    const double b = edge->scalars[columns[1]][i];
    for (const double index : {a, b}) {
      if (!(index >= 0 && index < n) || index != std::floor(index)) {
        ply.fail(*edge, i,
                 "node " + parsing::formatNumber(index) + " is out of range: expected 0-based indices in 0 ... " +
                     std::to_string(vertex->count - 1));
      }
    }
    if (a == b)
      ply.fail(*edge, i, "self-loop: an edge from node " + std::to_string(static_cast<long long>(a)) + " to itself");
    skeleton.edges.emplace_back(static_cast<int>(a), static_cast<int>(b));
  }
  return skeleton;
}

/// CGAL's .polylines.txt: one polyline per line, `n x1 y1 z1 … xn yn zn`. Points closer than 1e-9 × the
/// bounding-box diagonal (identical ones included) are one node, which joins polylines at shared end points;
/// segments of length zero after merging are dropped.
core::Skeleton readPolylines(std::string_view text, const std::string& file) {
  constexpr double kMergeTolerance = 1e-9;  // × bounding-box diagonal
  LineReader reader(text, file);
  std::vector<core::Vec3> points;
  std::vector<std::vector<int>> polylines;
  while (reader.next()) {
    const long long n = reader.integer(0, "the number of points of the polyline");
    if (n < 1) reader.fail("expected a polyline of at least 1 point, found " + std::to_string(n));
    // n is compared with (size - 1) / 3 first: 1 + 3 n overflows for counts that no line can hold.
    if (static_cast<unsigned long long>(n) > (reader.size() - 1) / 3 ||
        reader.size() != 1 + 3 * static_cast<std::size_t>(n)) {
      const std::string total = n < 1'000'000'000'000 ? " = " + std::to_string(1 + 3 * n) : "";
      reader.fail("expected 1 + 3 * " + std::to_string(n) + total + " numbers for a polyline of " + std::to_string(n) +
                  " points, found " + std::to_string(reader.size()));
    }
    std::vector<int>& polyline = polylines.emplace_back();
    for (long long k = 0; k < n; ++k) {
      polyline.push_back(static_cast<int>(points.size()));
      points.push_back(reader.point(1 + 3 * k, "point " + std::to_string(k + 1)));
    }
  }
  core::Vec3 lo = core::Vec3::Constant(std::numeric_limits<double>::infinity());
  core::Vec3 hi = -lo;
  for (const core::Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double tolerance = points.empty() ? 0.0 : kMergeTolerance * (hi - lo).norm();
  const double cell = tolerance > 0 ? tolerance : 1.0;
  // Grid of cell size `tolerance`: points within the tolerance lie in neighbouring cells.
  std::map<std::array<long long, 3>, std::vector<int>> grid;
  core::Skeleton skeleton;
  std::vector<int> nodeOfPoint(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const core::Vec3 scaled = (points[i] - lo) / cell;
    const std::array<long long, 3> key{std::llround(std::floor(scaled.x())), std::llround(std::floor(scaled.y())),
                                       std::llround(std::floor(scaled.z()))};
    int found = -1;
    for (long long dx = -1; dx <= 1 && found < 0; ++dx) {
      for (long long dy = -1; dy <= 1 && found < 0; ++dy) {
        for (long long dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = grid.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it == grid.end()) continue;
          for (const int node : it->second) {
            if ((skeleton.nodes[node] - points[i]).norm() <= tolerance) {
              found = node;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = skeleton.nodeCount();
      skeleton.nodes.push_back(points[i]);
      grid[key].push_back(found);
    }
    nodeOfPoint[i] = found;
  }
  for (const std::vector<int>& polyline : polylines) {
    for (std::size_t k = 1; k < polyline.size(); ++k) {
      const int a = nodeOfPoint[polyline[k - 1]];
      const int b = nodeOfPoint[polyline[k]];
      if (a != b) skeleton.edges.emplace_back(a, b);
    }
  }
  return skeleton;
}

/// SWC (neuron morphology): `id type x y z radius parent`, `#` comments, ids positive, parent -1 = root.
core::Skeleton readSwc(std::string_view text, const std::string& file) {
  LineReader reader(text, file, {.commas = false, .comment = '#'});
  IdGraph graph(file, 1);
  while (reader.next()) {
    reader.expectTokens(7, "id type x y z radius parent");
    const long long id = reader.integer(0, "the node id");
    graph.addNode(reader, id, reader.point(2, "the node"));
    const long long parent = reader.integer(6, "the parent id");
    if (parent != -1) graph.addEdge(reader, id, parent);
  }
  return graph.resolve();
}

/// TGF (libigl): `id x y z` lines, a `#` line, then `a b` bone lines (1-based ids; extra columns ignored);
/// anything after a second `#` line is ignored.
core::Skeleton readTgf(std::string_view text, const std::string& file) {
  LineReader reader(text, file);
  IdGraph graph(file, 1);
  int section = 0;
  while (reader.next() && section < 2) {
    if (reader.token(0) == "#") {
      ++section;
    } else if (section == 0) {
      reader.expectTokens(4, "id x y z");
      graph.addNode(reader, reader.integer(0, "the node id"), reader.point(1, "the node"));
    } else {
      reader.expectTokens(2, "a b");
      graph.addEdge(reader, reader.integer(0, "the first node"), reader.integer(1, "the second node"));
    }
  }
  return graph.resolve();
}

/// `.skeleton` (cloudcontr): `id x y z parent`, ids 0-based, parent -1 = root.
core::Skeleton readParentList(std::string_view text, const std::string& file) {
  LineReader reader(text, file, {.commas = false, .comment = '#'});
  IdGraph graph(file, 0);
  while (reader.next()) {
    reader.expectTokens(5, "id x y z parent");
    const long long id = reader.integer(0, "the node id");
    graph.addNode(reader, id, reader.point(1, "the node"));
    const long long parent = reader.integer(4, "the parent id");
    if (parent != -1) graph.addEdge(reader, id, parent);
  }
  return graph.resolve();
}

std::string lowerName(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  return name;
}

bool endsWith(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

/// Shortest text that reads back as exactly `value`.
std::string exact(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

void checkEdges(const std::filesystem::path& path, const core::Skeleton& skeleton) {
  for (const auto& [a, b] : skeleton.edges) {
    if (a < 0 || b < 0 || a >= skeleton.nodeCount() || b >= skeleton.nodeCount()) {
      throw OutputError(path.string() + ": cannot write edge {" + std::to_string(a) + ", " + std::to_string(b) +
                        "}: the skeleton has " + std::to_string(skeleton.nodeCount()) + " nodes");
    }
  }
}

using SkeletonParser = core::Skeleton (*)(std::string_view, const std::string&);

/// The reader of a skeleton file by its name; nullptr for the joint formats (.csv, .json). Fails for an unknown
/// extension.
SkeletonParser skeletonParser(const std::string& file) {
  const std::string name = lowerName(file);
  // No other skeleton format is CSV or JSON: both are joint sets (.joints.csv / .joints.json by convention).
  if (endsWith(name, ".csv") || endsWith(name, ".json")) return nullptr;
  if (endsWith(name, ".polylines.txt")) return readPolylines;
  if (endsWith(name, ".cg")) return readCg;
  if (endsWith(name, ".obj")) return readObjSkeleton;
  if (endsWith(name, ".ply")) return readPlySkeleton;
  if (endsWith(name, ".swc")) return readSwc;
  if (endsWith(name, ".tgf")) return readTgf;
  if (endsWith(name, ".skeleton")) return readParentList;
  fail(file, "unknown skeleton extension " + excerpt(std::filesystem::path(file).extension().string()) +
                 " (supported: .cg, .obj, .ply, .polylines.txt, .swc, .tgf, .skeleton, .csv and .json joints)");
}

core::Skeleton checkedSkeleton(core::Skeleton skeleton, const std::string& file) {
  if (skeleton.nodeCount() < 2) {
    fail(file, "expected a skeleton of at least 2 nodes, found " + std::to_string(skeleton.nodeCount()));
  }
  return skeleton;
}

}  // namespace

core::Skeleton readSkeleton(const std::filesystem::path& path) {
  const std::string file = path.string();
  const SkeletonParser parser = skeletonParser(file);
  if (parser == nullptr) return readJointSkeleton(path).skeleton;
  parsing::ReadLimits limits;
  limits.maxBytes = parsing::kMaxSkeletonFileBytes;
  limits.kind = "skeleton";
  limits.text = !file.ends_with(".ply") && !file.ends_with(".PLY");
  if (!limits.text) {
    limits.magic = "ply";
    limits.magicWhat = "expected 'ply' on the first line";
  }
  return checkedSkeleton(parser(parsing::readWholeFile(path, limits), file), file);
}

core::Skeleton parseSkeleton(std::string_view bytes, const std::string& name) {
  const SkeletonParser parser = skeletonParser(name);
  if (parser == nullptr) return parseJointSkeleton(bytes, name).skeleton;
  if (bytes.empty()) fail(name, "the file is empty");
  return checkedSkeleton(parser(bytes, name), name);
}

void writeSkeleton(const std::filesystem::path& path, const core::Skeleton& skeleton,
                   const std::vector<std::filesystem::path>& protectedInputs, OutputGroup* group) {
  checkEdges(path, skeleton);
  const std::string name = lowerName(path);
  if (endsWith(name, ".cg")) {
    writeFileAtomically(
        path,
        [&](std::ostream& out) {
          out << "# D:3 NV:" << skeleton.nodes.size() << " NE:" << skeleton.edges.size() << "\n";
          for (const core::Vec3& p : skeleton.nodes) {
            out << "v " << exact(p.x()) << ' ' << exact(p.y()) << ' ' << exact(p.z()) << '\n';
          }
          for (const auto& [a, b] : skeleton.edges) out << "e " << a + 1 << ' ' << b + 1 << '\n';
        },
        protectedInputs, group);
  } else if (endsWith(name, ".ply")) {
    // Ascii: skeletons are small, and the text stays readable; coordinates are written exactly.
    writeFileAtomically(
        path,
        [&](std::ostream& out) {
          out << "ply\nformat ascii 1.0\ncomment SymSkel skeleton\nelement vertex " << skeleton.nodes.size()
              << "\nproperty double x\nproperty double y\nproperty double z\nelement edge " << skeleton.edges.size()
              << "\nproperty int vertex1\nproperty int vertex2\nend_header\n";
          for (const core::Vec3& p : skeleton.nodes) {
            out << exact(p.x()) << ' ' << exact(p.y()) << ' ' << exact(p.z()) << '\n';
          }
          for (const auto& [a, b] : skeleton.edges) out << a << ' ' << b << '\n';
        },
        protectedInputs, group);
  } else {
    throw OutputError(path.string() + ": " + skeletonWriteProblem(path));
  }
}

std::string skeletonWriteProblem(const std::filesystem::path& path) {
  const std::string name = lowerName(path);
  if (endsWith(name, ".cg") || endsWith(name, ".ply")) return {};
  return "unknown skeleton extension " + excerpt(path.extension().string()) + " for writing (supported: .cg, .ply)";
}

std::vector<int> readSurfaceMap(const std::filesystem::path& path, std::size_t pointCount, int nodeCount) {
  // One node index per point: 24 bytes a line is more than any index with its line break, comments aside.
  parsing::ReadLimits limits;
  limits.maxBytes = 24 * static_cast<std::uint64_t>(pointCount) + (1 << 20);
  limits.kind = "surface map for this cloud";
  limits.text = true;
  return parseSurfaceMap(parsing::readWholeFile(path, limits), path.string(), pointCount, nodeCount);
}

std::vector<int> parseSurfaceMap(std::string_view text, const std::string& file, std::size_t pointCount,
                                 int nodeCount) {
  if (text.empty()) fail(file, "the file is empty");
  LineReader reader(text, file, {.commas = false, .comment = '#'});
  std::vector<int> map;
  map.reserve(pointCount);
  while (reader.next()) {
    if (reader.size() != 1) reader.fail("expected one node index per line, found " + excerpt(reader.text()));
    if (map.size() == pointCount) {
      reader.fail("expected " + std::to_string(pointCount) + " lines (one per point), found more");
    }
    const long long node = reader.integer(0, "the node index");
    if (node < -1 || node >= nodeCount) {
      reader.fail("node " + std::to_string(node) + " is out of range: expected -1 (unmapped) or 0 ... " +
                  std::to_string(nodeCount - 1));
    }
    map.push_back(static_cast<int>(node));
  }
  if (map.size() != pointCount) {
    failAtLine(
        file, reader.line(),
        "expected " + std::to_string(pointCount) + " lines (one per point), found " + std::to_string(map.size()));
  }
  return map;
}

void writeSurfaceMap(const std::filesystem::path& path, const std::vector<int>& pointToNode,
                     const std::vector<std::filesystem::path>& protectedInputs, OutputGroup* group) {
  writeFileAtomically(
      path,
      [&](std::ostream& out) {
        for (const int node : pointToNode) out << node << '\n';
      },
      protectedInputs, group);
}

}  // namespace symskel::io
