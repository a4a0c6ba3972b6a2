// The mean curvature skeleton through CGAL; see skeleton_mcf.h. The only translation unit of the core that includes
// CGAL (its headers take most of this file's build time).
// Before any CGAL header: CGAL's containers take their allocator from this macro (CGAL/memory.h).
#include "ordered_arena.h"
#define CGAL_ALLOCATOR(T) symskel::core::ordered_arena::OrderedAllocator<T>

#include "symskel/core/skeleton_mcf.h"

#include "symskel/core/error.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/extract_mean_curvature_flow_skeleton.h>

#include <sys/resource.h>

#include <algorithm>
#include <map>
#include <string>

namespace symskel::core {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Skeletonization = CGAL::Mean_curvature_flow_skeletonization<Mesh>;

/// The address space reserved for the flow's elements: 8 kB a vertex and 32 MB (it used 1.8 kB a vertex on the
/// bundled elephant), at most an eighth of an address-space limit (`ulimit -v`), which the reservation counts against.
std::size_t arenaCapacity(std::size_t vertices) {
  std::size_t capacity = std::size_t{8192} * vertices + (std::size_t{32} << 20);
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    capacity = std::min<std::size_t>(capacity, static_cast<std::size_t>(limit.rlim_cur / 8));
  }
  return capacity;
}

}  // namespace

SkeletonExtraction extractMeanCurvatureSkeleton(const std::vector<Vec3>& points,
                                                const std::vector<std::array<int, 3>>& triangles) {
  const int n = static_cast<int>(points.size());
  if (n < 4 || triangles.empty()) throw InputError("mean curvature skeleton: expected a closed triangle mesh");
  const PrincipalFrame frame = principalFrame(points);
  Mesh mesh;
  std::vector<Mesh::Vertex_index> vertex(points.size());
  for (int i = 0; i < n; ++i) {
    if (!points[i].allFinite())
      throw InputError("mean curvature skeleton: vertex " + std::to_string(i) + " is not finite");
    const Vec3 local = frame.toLocal(points[i]);
    vertex[i] = mesh.add_vertex(Kernel::Point_3(local.x(), local.y(), local.z()));
  }
  std::vector<bool> used(points.size(), false);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& [a, b, c] = triangles[t];
    if (a < 0 || b < 0 || c < 0 || a >= n || b >= n || c >= n || a == b || b == c || a == c ||
        mesh.add_face(vertex[a], vertex[b], vertex[c]) == Mesh::null_face()) {
      throw InputError("mean curvature skeleton: face " + std::to_string(t) +
                       " makes the mesh non-manifold (expected a closed 2-manifold)");
    }
    used[a] = used[b] = used[c] = true;
  }
  for (int i = 0; i < n; ++i) {
    if (!used[i]) throw InputError("mean curvature skeleton: vertex " + std::to_string(i) + " is in no face");
  }
  for (const Mesh::Halfedge_index h : mesh.halfedges()) {
    if (mesh.is_border(h)) throw InputError("mean curvature skeleton: the mesh has a border (expected a closed mesh)");
  }

  Skeletonization::Skeleton skeleton;
  bool reproducible = false;
  {
    // The flow's order follows the addresses of its mesh elements (ordered_arena.h): they come from one range, in
    // the order they are made (arenaCapacity).
    const ordered_arena::OrderedArenaScope ordered(arenaCapacity(points.size()));
    CGAL::extract_mean_curvature_flow_skeleton(mesh, skeleton);
    reproducible = ordered.ordered();
  }

  SkeletonExtraction result;
  result.pointToNode.assign(points.size(), -1);
  result.contracted = points;
  std::map<Skeletonization::Skeleton::vertex_descriptor, int> nodeOf;
  for (const auto v : CGAL::make_range(vertices(skeleton))) {
    const int node = result.skeleton.nodeCount();
    nodeOf[v] = node;
    const auto& p = skeleton[v].point;
    result.skeleton.nodes.push_back(frame.fromLocal(Vec3(p.x(), p.y(), p.z())));
    for (const Mesh::Vertex_index collapsed : skeleton[v].vertices) {
      result.pointToNode[collapsed.idx()] = node;
      result.contracted[collapsed.idx()] = result.skeleton.nodes.back();
    }
  }
  for (const auto e : CGAL::make_range(edges(skeleton)))
    result.skeleton.edges.emplace_back(nodeOf[source(e, skeleton)], nodeOf[target(e, skeleton)]);
  if (result.skeleton.nodeCount() < 2) throw InputError("mean curvature skeleton: the flow left fewer than two nodes");
  if (!reproducible) {
    result.notes.emplace_back(
        "mean curvature skeleton: no address range could be reserved for the flow's elements "
        "(the address-space limit), so this skeleton may differ from run to run");
  }
  return result;
}

}  // namespace symskel::core
