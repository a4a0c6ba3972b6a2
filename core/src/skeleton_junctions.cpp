#include "symskel/core/skeleton_junctions.h"

#include "symskel/core/error.h"
#include "symskel/core/point_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <string>
#include <utility>

namespace symskel::core {
namespace {

// The skeleton under repair. Nodes are never renumbered while the repair runs (removed ones are marked dead), so
// the many edits do not go through the renumbering edit primitives of skeleton_edit.h; `toSkeleton` renumbers once.
struct Graph {
  std::vector<Vec3> position;
  std::vector<std::set<int>> neighbours;
  std::vector<bool> alive;

  int add(const Vec3& at) {
    position.push_back(at);
    neighbours.emplace_back();
    alive.push_back(true);
    return static_cast<int>(position.size()) - 1;
  }
  void connect(int a, int b) {
    if (a == b) return;
    neighbours[a].insert(b);
    neighbours[b].insert(a);
  }
  void disconnect(int a, int b) {
    neighbours[a].erase(b);
    neighbours[b].erase(a);
  }
  void remove(int node) {
    for (const int other : neighbours[node]) neighbours[other].erase(node);
    neighbours[node].clear();
    alive[node] = false;
  }
  [[nodiscard]] int degree(int node) const { return static_cast<int>(neighbours[node].size()); }
};

// Distance to the cloud: the radius of the largest empty ball centred at a position, which is largest on the
// medial axis (Blum); for a position inside the shape it approximates the inscribed-ball radius.
class DepthField {
 public:
  explicit DepthField(const std::vector<Vec3>& points)
      : m_points(points), m_index(points), m_frame(principalFrame(points)) {}
  [[nodiscard]] double depth(const Vec3& at) const { return (m_points[m_index.nearest(at)] - at).norm(); }
  /// Whether `at` lies in the cloud's principal box (types.h; unlike the axis-aligned box, the same however the
  /// cloud is turned). Outside an open scan the distance to the cloud grows without bound, so neither a centre nor
  /// a step of the ascent may leave the box (a medial ball's centre never does).
  [[nodiscard]] bool inBox(const Vec3& at) const {
    return (m_frame.toLocal(at).cwiseAbs().array() <= 0.5 * m_frame.extent.array()).all();
  }
  /// Whether the cloud encloses `at`: of the rays from it along the 26 directions of a 3×3×3 stencil in the
  /// principal axes, at most
  /// `escaping` leave the principal box without passing within `touch` of a cloud point. Deep places outside the
  /// body (below a tail, between legs) have the distance of a medial ball but see out on one side; a place inside
  /// a closed or a scanned surface sees the surface in all but a few directions (the scan's holes).
  [[nodiscard]] bool encloses(const Vec3& at, double touch, int escaping) const {
    if (!(touch > 0)) return true;  // no spacing to march by: the test cannot tell
    int escaped = 0;
    for (int x = -1; x <= 1; ++x) {
      for (int y = -1; y <= 1; ++y) {
        for (int z = -1; z <= 1; ++z) {
          if (x == 0 && y == 0 && z == 0) continue;
          const Vec3 direction = m_frame.axes * Vec3(x, y, z).normalized();  // turns with the cloud
          Vec3 ray = at;
          bool hit = false;
          for (int step = 0; step < 4096 && inBox(ray); ++step) {
            const double clearance = depth(ray);
            if (clearance <= touch) {
              hit = true;
              break;
            }
            ray += std::max(clearance - touch, 0.5 * touch) * direction;  // sphere tracing
          }
          if (!hit && ++escaped > escaping) return false;
        }
      }
    }
    return true;
  }
  // Steps away from the nearest cloud point while the depth grows: towards the centre of the largest ball.
  [[nodiscard]] Vec3 ascend(Vec3 at, int steps) const {
    double current = depth(at);
    for (int step = 0; step < steps && current > 0; ++step) {
      const Vec3 away = (at - m_points[m_index.nearest(at)]).normalized();
      const Vec3 next = at + 0.5 * current * away;
      if (!inBox(next)) break;
      const double deeper = depth(next);
      if (deeper <= current) break;
      at = next;
      current = deeper;
    }
    return at;
  }

 private:
  const std::vector<Vec3>& m_points;
  PointIndex m_index;
  PrincipalFrame m_frame;
};

// Whether the segment a–b runs through a gap of the shape: it touches the cloud (passes within `touch` of it) at
// two places with a stretch between them that is clear of the cloud by more than 2·touch (the gap), and is deeper
// than `deep` before the first touch and after the last (the bone starts and ends inside the shape). A bone that
// only grazes the surface, or ends on it, touches it once and stays.
bool leavesShape(const DepthField& field, const Vec3& a, const Vec3& b, double step, double touch, double deep) {
  const int samples = std::max(2, static_cast<int>(std::ceil((b - a).norm() / step)));
  std::vector<double> depth(samples + 1);
  for (int k = 0; k <= samples; ++k) depth[k] = field.depth(a + (b - a) * (static_cast<double>(k) / samples));
  const auto first = std::find_if(depth.begin(), depth.end(), [&](double d) { return d < touch; });
  const auto last = std::find_if(depth.rbegin(), depth.rend(), [&](double d) { return d < touch; });
  if (first == depth.end() || first == depth.begin() || last == depth.rbegin()) return false;
  const auto lastForward = last.base() - 1;
  if (std::distance(first, lastForward) < 2) return false;
  const bool gap = *std::max_element(first, lastForward) > 2 * touch;
  const bool startsInside = *std::max_element(depth.begin(), first) > deep;
  const bool endsInside = *std::max_element(lastForward, depth.end()) > deep;
  return gap && startsInside && endsInside;
}

// Whether the segment a–b stays inside the shape as far as the cloud tells: once deeper than `deep` it never comes
// within `touch` of the cloud again (a start on the surface, as contraction leaves some junctions, is allowed). The
// depth field does not know inside from outside, so this keeps a junction from moving into a gap.
bool staysInside(const DepthField& field, const Vec3& a, const Vec3& b, double step, double touch, double deep) {
  const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  bool inside = false;
  for (int k = 0; k <= samples; ++k) {
    const double depth = field.depth(a + (b - a) * (static_cast<double>(k) / samples));
    inside = inside || depth > deep;
    if (inside && depth < touch) return false;
  }
  return true;
}

// A chain from a junction: the junction, then nodes of degree 2, then the end (terminal, junction or the start).
std::vector<int> chainFrom(const Graph& graph, int start, int first) {
  std::vector<int> chain{start, first};
  int previous = start;
  int current = first;
  while (graph.degree(current) == 2 && current != start) {
    const auto it = graph.neighbours[current].begin();
    const int next = *it == previous ? *std::next(it) : *it;
    previous = current;
    current = next;
    chain.push_back(current);
  }
  return chain;
}

// How far a junction may approach each of its neighbouring junctions: along the direction to it, at most a share
// of the chain between them.
struct Leash {
  Vec3 origin = Vec3::Zero();
  std::vector<std::pair<Vec3, double>> limits;  // unit direction to a neighbouring junction, largest approach
  [[nodiscard]] bool allows(const Vec3& at) const {
    return std::all_of(limits.begin(), limits.end(),
                       [&](const auto& limit) { return (at - origin).dot(limit.first) <= limit.second; });
  }
};

struct Candidate {
  Vec3 centre;
  double radius = -1;
  int chain = -1;    // the chain it was found on (-1: the junction itself)
  int segment = -1;  // it lies past chain[segment] (towards chain[segment + 1])
};

class Repairer {
 public:
  Repairer(const std::vector<Vec3>& points, const Skeleton& skeleton, const std::vector<int>& map,
           const JunctionOptions& options)
      : m_points(points), m_field(points), m_options(options), m_map(map) {
    for (const Vec3& node : skeleton.nodes) m_graph.add(node);
    for (const auto& [a, b] : skeleton.edges) m_graph.connect(a, b);
    const PointIndex index(points);
    m_spacing = sampledMeanSpacing(points, index);
  }

  JunctionRepair run() {
    // Inner branches first: one of them makes a junction of its own, which would hold the next one back.
    removeInnerTwigs();
    const int original = static_cast<int>(m_graph.position.size());
    for (int node = 0; node < original; ++node) {
      if (m_graph.alive[node] && m_graph.degree(node) >= 3) relocate(node);
    }
    removeInnerTwigs();
    cutCrossingBones();
    mergeCloseJunctions();
    return finish();
  }

 private:
  // Moves junction `junction` to the deepest place near it along its bones and re-attaches its chains there.
  void relocate(int junction) {
    std::vector<std::vector<int>> chains;
    for (const int first : m_graph.neighbours[junction]) chains.push_back(chainFrom(m_graph, junction, first));
    // A loop through the junction would be walked twice; such junctions stay as they are.
    for (const auto& chain : chains) {
      if (chain.back() == junction) return;
    }
    // Two junctions joined by a short body chain (a quadruped's shoulders and hips) must not walk towards each
    // other and meet: the centre stays within `junctionShare` of the shortest chain to another junction.
    // Only the approach counts: a junction may move sideways across the body (a shoulder junction to the chest's
    // centre) as far as the search reaches.
    const Vec3 origin = m_graph.position[junction];
    Leash leash;
    for (const auto& chain : chains) {
      if (m_graph.degree(chain.back()) < 3 || chain.back() == junction) continue;
      double length = 0;
      for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
        length += (m_graph.position[chain[k + 1]] - m_graph.position[chain[k]]).norm();
      }
      const Vec3 towards = m_graph.position[chain.back()] - origin;
      if (towards.norm() > 0) leash.limits.emplace_back(towards.normalized(), m_options.junctionShare * length);
    }
    leash.origin = origin;
    Candidate best{m_field.ascend(origin, m_options.ascentSteps)};
    if (!leash.allows(best.centre) || !enclosed(best.centre)) best.centre = origin;
    best.radius = m_field.depth(best.centre);
    const double step = std::max(m_spacing, 1e-12);
    for (int c = 0; c < static_cast<int>(chains.size()); ++c) {
      const auto& chain = chains[c];
      double walked = 0;
      double deepest = m_field.depth(m_graph.position[junction]);
      bool done = false;
      for (int k = 0; k + 1 < static_cast<int>(chain.size()) && !done; ++k) {
        const Vec3& a = m_graph.position[chain[k]];
        const Vec3& b = m_graph.position[chain[k + 1]];
        const double length = (b - a).norm();
        // The chain's end node is not a candidate: a terminal is on the surface, another junction has its own turn.
        const bool last = k + 2 == static_cast<int>(chain.size());
        const int samples = std::max(1, static_cast<int>(std::ceil(length / step)));
        for (int i = 1; i <= samples - (last ? 1 : 0); ++i) {
          walked += length / samples;
          const Vec3 at = a + (b - a) * (static_cast<double>(i) / samples);
          deepest = std::max(deepest, m_field.depth(at));
          if (walked > m_options.searchReach * deepest) {
            done = true;
            break;
          }
          if (!leash.allows(at)) {
            done = true;
            break;
          }
          const Vec3 centre = m_field.ascend(at, m_options.ascentSteps);
          const double radius = m_field.depth(centre);
          if (radius > best.radius && leash.allows(centre) && inside(m_graph.position[junction], at) &&
              inside(at, centre) && enclosed(centre))
            best = Candidate{centre, radius, c, i == samples ? k + 1 : k};
        }
      }
    }
    const double zone = m_options.zone * best.radius;
    std::vector<int> absorbed{junction};
    std::vector<int> attached;
    for (int c = 0; c < static_cast<int>(chains.size()); ++c) {
      const auto& chain = chains[c];
      // On the chain the centre was found on, the nodes between the junction and the centre are passed.
      int k = c == best.chain ? best.segment + 1 : 1;
      for (int passed = 1; passed < k; ++passed) absorbed.push_back(chain[passed]);
      const int end = static_cast<int>(chain.size()) - 1;
      while (k < end && (m_graph.position[chain[k]] - best.centre).norm() < zone) absorbed.push_back(chain[k++]);
      const bool terminalInside =
          k == end && m_graph.degree(chain[k]) == 1 && (m_graph.position[chain[k]] - best.centre).norm() < zone;
      if (terminalInside) {
        absorbed.push_back(chain[k]);  // a twig inside the junction's ball
        continue;
      }
      attached.push_back(chain[k]);
    }
    if (attached.empty()) return;
    balance(best, attached, leash);
    const int centre = m_graph.add(best.centre);
    std::vector<int> receivers = attached;
    receivers.push_back(centre);
    for (const int node : absorbed) m_graph.remove(node);
    reassign(absorbed, receivers);
    for (const int node : attached) m_graph.connect(centre, node);
    ++m_moved;
    m_notes.push_back("junction " + std::to_string(junction) + " moved by " +
                      std::to_string((best.centre - m_graph.position[junction]).norm()) +
                      " to the centre of a ball of radius " + std::to_string(best.radius) + ", " +
                      std::to_string(absorbed.size() - 1) + " nodes absorbed");
  }

  // The deepest place is poorly defined across a flat body (a torso's medial axis is a sheet of nearly equal
  // depth), so the centre then moves to where the attached tubes balance: the mean of the directions to their
  // attachment nodes, each clipped to the search reach so that a long bone to a distant node does not pull it away,
  // followed by the ascent back to the medial axis. It stops when a step would leave the deep region.
  void balance(Candidate& best, const std::vector<int>& attached, const Leash& leash) const {
    if (attached.size() < 2) return;
    const double reach = m_options.searchReach * best.radius;
    for (int step = 0; step < m_options.balanceSteps; ++step) {
      Vec3 shift = Vec3::Zero();
      for (const int node : attached) {
        Vec3 towards = m_graph.position[node] - best.centre;
        if (towards.norm() > reach) towards *= reach / towards.norm();
        shift += towards;
      }
      const Vec3 next =
          m_field.ascend(best.centre + shift / static_cast<double>(attached.size()), m_options.ascentSteps);
      const double radius = m_field.depth(next);
      if (radius < m_options.balanceDepth * best.radius || !leash.allows(next) || !inside(best.centre, next) ||
          !enclosed(next))
        return;
      best.centre = next;
      best.radius = std::max(radius, best.radius * m_options.balanceDepth);
    }
  }

  // A terminal branch that ends inside the body next to another part of the skeleton is a second, contracted
  // copy of that part (a torso sheet that thinned into two curves), not a limb: a limb's end is separated from
  // every other part by a gap or by more than a body radius. Its nodes are removed and their points go to the
  // junction and the part it copies.
  void removeInnerTwigs() {
    if (m_options.innerTwig <= 0) return;
    for (int terminal = 0; terminal < static_cast<int>(m_graph.position.size()); ++terminal) {
      if (!m_graph.alive[terminal] || m_graph.degree(terminal) != 1) continue;
      const std::vector<int> chain = chainFrom(m_graph, terminal, *m_graph.neighbours[terminal].begin());
      const int junction = chain.back();
      if (junction == terminal || m_graph.degree(junction) < 3) continue;
      const std::set<int> own(chain.begin(), chain.end());
      const Vec3& tip = m_graph.position[terminal];
      int nearest = -1;
      double nearestDistance = std::numeric_limits<double>::infinity();
      for (int node = 0; node < static_cast<int>(m_graph.position.size()); ++node) {
        if (!m_graph.alive[node] || m_graph.degree(node) == 0 || own.contains(node)) continue;
        const double distance = (m_graph.position[node] - tip).norm();
        if (distance < nearestDistance) {
          nearestDistance = distance;
          nearest = node;
        }
      }
      if (nearest < 0) continue;
      const Vec3& other = m_graph.position[nearest];
      if (nearestDistance > m_options.innerTwig * m_field.depth(other) || !inside(tip, other)) continue;
      std::vector<int> removed(chain.begin(), chain.end() - 1);
      std::vector<int> receivers{junction, nearest};
      receivers.insert(receivers.end(), m_graph.neighbours[nearest].begin(), m_graph.neighbours[nearest].end());
      for (const int node : removed) m_graph.remove(node);
      reassign(removed, receivers);
      ++m_innerTwigs;
      m_notes.push_back("branch of " + std::to_string(removed.size()) + " nodes from junction " +
                        std::to_string(junction) + " ends inside the body next to node " + std::to_string(nearest) +
                        ": removed");
    }
  }

  // Points of removed nodes go to the nearest of `receivers`.
  void reassign(const std::vector<int>& removed, const std::vector<int>& receivers) {
    const std::set<int> gone(removed.begin(), removed.end());
    for (std::size_t p = 0; p < m_map.size(); ++p) {
      if (m_map[p] < 0 || !gone.contains(m_map[p])) continue;
      double nearest = std::numeric_limits<double>::infinity();
      for (const int node : receivers) {
        const double distance = (m_graph.position[node] - m_points[p]).squaredNorm();
        if (distance < nearest) {
          nearest = distance;
          m_map[p] = node;
        }
      }
    }
  }

  [[nodiscard]] bool leaves(const Vec3& a, const Vec3& b) const {
    return leavesShape(m_field, a, b, 0.5 * m_spacing, m_options.crossing * m_spacing,
                       m_options.crossingDepth * m_spacing);
  }

  // A junction's new centre must be enclosed by the cloud (DepthField::encloses): 4 of the 26 rays may escape
  // through a scan's holes or between touching parts.
  [[nodiscard]] bool enclosed(const Vec3& at) const { return m_field.encloses(at, 2 * m_spacing, 4); }

  [[nodiscard]] bool inside(const Vec3& a, const Vec3& b) const {
    if (!m_field.inBox(a) || !m_field.inBox(b)) return false;
    // Twice the cutting touch: a centre that might lie outside is only passed over, while a bone cut loses it.
    return staysInside(m_field, a, b, 0.5 * m_spacing, 2 * m_options.crossing * m_spacing,
                       m_options.crossingDepth * m_spacing);
  }

  // Labels the live nodes reachable from `start` without the edge {cutA, cutB}.
  std::vector<int> componentOf(int start) const {
    std::vector<int> component{start};
    std::vector<bool> seen(m_graph.position.size(), false);
    seen[start] = true;
    for (std::size_t i = 0; i < component.size(); ++i) {
      for (const int next : m_graph.neighbours[component[i]]) {
        if (!seen[next]) {
          seen[next] = true;
          component.push_back(next);
        }
      }
    }
    return component;
  }

  // Removes bones that cross the surface; a part cut off is re-attached at the nearest place of the rest that a
  // bone inside the shape reaches (a node, or a new node on a bone).
  void cutCrossingBones() {
    std::vector<std::pair<int, int>> edges;
    for (int a = 0; a < static_cast<int>(m_graph.position.size()); ++a) {
      for (const int b : m_graph.neighbours[a]) {
        if (a < b) edges.emplace_back(a, b);
      }
    }
    for (const auto& [a, b] : edges) {
      if (!m_graph.alive[a] || !m_graph.alive[b] || !m_graph.neighbours[a].contains(b)) continue;
      if (!leaves(m_graph.position[a], m_graph.position[b])) continue;
      m_graph.disconnect(a, b);
      ++m_cut;
      const std::vector<int> sideA = componentOf(a);
      if (std::find(sideA.begin(), sideA.end(), b) != sideA.end()) {
        m_notes.push_back("bone " + std::to_string(a) + "-" + std::to_string(b) + " leaves the shape: removed");
        continue;
      }
      const std::vector<int> sideB = componentOf(b);
      const bool aIsSmaller = sideA.size() < sideB.size();
      const std::vector<int>& large = aIsSmaller ? sideB : sideA;
      if (!reattach(aIsSmaller ? a : b, large)) {
        m_graph.connect(a, b);  // nothing better inside the shape: keep the bone rather than lose the part
        --m_cut;
        continue;
      }
      m_notes.push_back("bone " + std::to_string(a) + "-" + std::to_string(b) +
                        " leaves the shape: removed, the cut part re-attached inside");
    }
  }

  // Connects `node` to the nearest position on the bones of `target` that a bone inside the shape reaches.
  bool reattach(int node, const std::vector<int>& target) {
    struct Place {
      double distance;
      int a;
      int b;  // -1: the node a itself
      Vec3 at;
    };
    std::vector<Place> places;
    const Vec3& from = m_graph.position[node];
    const std::set<int> inTarget(target.begin(), target.end());
    for (const int a : target) {
      places.push_back({(m_graph.position[a] - from).norm(), a, -1, m_graph.position[a]});
      for (const int b : m_graph.neighbours[a]) {
        if (b < a || !inTarget.contains(b)) continue;
        const Vec3 d = m_graph.position[b] - m_graph.position[a];
        const double t = std::clamp((from - m_graph.position[a]).dot(d) / d.squaredNorm(), 0.0, 1.0);
        if (t <= 0 || t >= 1) continue;
        const Vec3 at = m_graph.position[a] + t * d;
        places.push_back({(at - from).norm(), a, b, at});
      }
    }
    std::sort(places.begin(), places.end(), [](const Place& x, const Place& y) { return x.distance < y.distance; });
    for (const Place& place : places) {
      if (leaves(from, place.at)) continue;
      int to = place.a;
      if (place.b >= 0) {
        to = m_graph.add(place.at);
        m_graph.disconnect(place.a, place.b);
        m_graph.connect(place.a, to);
        m_graph.connect(to, place.b);
      }
      m_graph.connect(node, to);
      return true;
    }
    return false;
  }

  // Two junctions within the larger one's ball are one junction: keep the deeper, move the other's bones to it.
  void mergeCloseJunctions() {
    bool merged = true;
    while (merged) {
      merged = false;
      for (int a = 0; a < static_cast<int>(m_graph.position.size()) && !merged; ++a) {
        if (!m_graph.alive[a] || m_graph.degree(a) < 3) continue;
        for (int b = a + 1; b < static_cast<int>(m_graph.position.size()) && !merged; ++b) {
          if (!m_graph.alive[b] || m_graph.degree(b) < 3) continue;
          const double ra = m_field.depth(m_graph.position[a]);
          const double rb = m_field.depth(m_graph.position[b]);
          if ((m_graph.position[a] - m_graph.position[b]).norm() >= m_options.mergeScale * std::max(ra, rb)) continue;
          const int keep = ra >= rb ? a : b;
          const int drop = keep == a ? b : a;
          // Only along a chain of the skeleton: both must lie on one path of degree-2 nodes (or be adjacent).
          const std::vector<int> between = chainBetween(keep, drop);
          if (between.empty()) continue;
          const std::set<int> dropNeighbours = m_graph.neighbours[drop];
          std::vector<int> removed(between.begin() + 1, between.end());
          for (const int node : removed) m_graph.remove(node);
          for (const int other : dropNeighbours) {
            if (m_graph.alive[other]) m_graph.connect(keep, other);
          }
          reassign(removed, {keep});
          ++m_merged;
          m_notes.push_back("junctions " + std::to_string(keep) + " and " + std::to_string(drop) + " merged");
          merged = true;
        }
      }
    }
  }

  // The chain keep, ..., drop through degree-2 nodes, empty if there is none.
  std::vector<int> chainBetween(int keep, int drop) const {
    for (const int first : m_graph.neighbours[keep]) {
      std::vector<int> chain = chainFrom(m_graph, keep, first);
      if (chain.back() == drop) return chain;
    }
    return {};
  }

  JunctionRepair finish() {
    JunctionRepair result;
    std::vector<int> renumbered(m_graph.position.size(), -1);
    for (std::size_t node = 0; node < m_graph.position.size(); ++node) {
      if (!m_graph.alive[node] || m_graph.degree(static_cast<int>(node)) == 0) continue;
      renumbered[node] = result.skeleton.nodeCount();
      result.skeleton.nodes.push_back(m_graph.position[node]);
    }
    for (std::size_t a = 0; a < m_graph.position.size(); ++a) {
      for (const int b : m_graph.neighbours[a]) {
        if (static_cast<int>(a) < b) result.skeleton.edges.emplace_back(renumbered[a], renumbered[b]);
      }
    }
    result.pointToNode.reserve(m_map.size());
    for (const int node : m_map) result.pointToNode.push_back(node < 0 ? -1 : renumbered[node]);
    result.movedJunctions = m_moved;
    result.cutBones = m_cut;
    result.mergedJunctions = m_merged;
    result.removedBranches = m_innerTwigs;
    result.notes = std::move(m_notes);
    return result;
  }

  const std::vector<Vec3>& m_points;
  DepthField m_field;
  JunctionOptions m_options;
  std::vector<int> m_map;
  Graph m_graph;
  double m_spacing = 0;
  int m_moved = 0;
  int m_cut = 0;
  int m_merged = 0;
  int m_innerTwigs = 0;
  std::vector<std::string> m_notes;
};

}  // namespace

JunctionRepair repairJunctions(const std::vector<Vec3>& points, const Skeleton& skeleton,
                               const std::vector<int>& pointToNode, const JunctionOptions& options) {
  if (pointToNode.size() != points.size()) {
    throw InputError("junction repair: the point-to-node map has " + std::to_string(pointToNode.size()) +
                     " entries, expected one per point (" + std::to_string(points.size()) + ")");
  }
  for (const int node : pointToNode) {
    if (node < -1 || node >= skeleton.nodeCount()) {
      throw InputError("junction repair: the point-to-node map names node " + std::to_string(node) +
                       ", expected -1 or 0.." + std::to_string(skeleton.nodeCount() - 1));
    }
  }
  if (!(options.searchReach >= 0) || options.ascentSteps < 0 || options.balanceSteps < 0 ||
      !(options.balanceDepth >= 0 && options.balanceDepth <= 1) || !(options.zone >= 0) || !(options.crossing >= 0) ||
      !(options.crossingDepth >= options.crossing) || !(options.mergeScale >= 0) ||
      !(options.junctionShare > 0 && options.junctionShare <= 0.5) || !(options.innerTwig >= 0)) {
    throw ParameterError(
        "junction repair: searchReach, zone, crossing and mergeScale must be >= 0, ascentSteps >= 0, crossingDepth "
        ">= crossing, junctionShare in (0, 0.5], innerTwig >= 0");
  }
  if (points.empty() || skeleton.nodeCount() < 2) {
    JunctionRepair unchanged;
    unchanged.skeleton = skeleton;
    unchanged.pointToNode = pointToNode;
    return unchanged;
  }
  return Repairer(points, skeleton, pointToNode, options).run();
}

}  // namespace symskel::core
