#include "symskel/core/regions.h"
#include "symskel/core/parallel.h"

#include "symskel/core/point_index.h"

#include "disjoint_sets.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <numeric>
#include <set>

namespace symskel::core {

namespace {

// Splits the samples of a pair cluster into two sides; returns a side (0/1) per sample of `members`, or an
// empty vector if one side would be empty.
std::vector<int> splitSides(const std::vector<int>& members, const RegionInputs& in) {
  const auto& sampleNode = *in.sampleNode;
  const auto& partnerNode = *in.partnerNode;
  std::map<int, int> local;  // node → row
  for (int s : members) local.emplace(sampleNode[s], 0);
  int rows = 0;
  for (auto& [node, row] : local) row = rows++;
  Eigen::MatrixXd adjacency = Eigen::MatrixXd::Zero(rows, rows);
  for (const auto& [a, b] : in.skeleton->edges) {
    const auto ia = local.find(a);
    const auto ib = local.find(b);
    if (ia != local.end() && ib != local.end()) {
      adjacency(ia->second, ib->second) += 1;
      adjacency(ib->second, ia->second) += 1;
    }
  }
  // Counterpart links push the two nodes to opposite sides; each node's links add up to weight 2 so that they
  // outweigh its (at most two) chain edges inside a limb.
  std::vector<int> links(rows, 0);
  for (int s : members) {
    if (partnerNode[s] >= 0 && local.count(partnerNode[s]) != 0) ++links[local[sampleNode[s]]];
  }
  for (int s : members) {
    const auto it = local.find(partnerNode[s]);
    if (partnerNode[s] < 0 || it == local.end()) continue;
    const int u = local[sampleNode[s]];
    const int v = it->second;
    if (u == v) continue;
    const double w = 2.0 / links[u];
    adjacency(u, v) -= w;
    adjacency(v, u) -= w;
  }
  // Signed Laplacian L = D̄ − A with D̄ the absolute row sums: its smallest eigenvector's signs give the
  // two-sided split that breaks the fewest same-side and opposite-side links.
  Eigen::MatrixXd laplacian = -adjacency;
  for (int r = 0; r < rows; ++r) laplacian(r, r) = adjacency.row(r).cwiseAbs().sum() - adjacency(r, r);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(laplacian);
  const Eigen::VectorXd vector = solver.eigenvectors().col(0);
  std::vector<int> side(members.size());
  int ones = 0;
  for (std::size_t k = 0; k < members.size(); ++k) {
    side[k] = vector(local[sampleNode[members[k]]]) > 0 ? 1 : 0;
    ones += side[k];
  }
  if (ones == 0 || ones == static_cast<int>(members.size())) return {};
  return side;
}

// The samples' neighbourhood along the surface: each sample's `neighbours` nearest samples whose nodes lie within
// `touchDistance` spacings of its own along the skeleton (symmetric, without duplicates).
std::vector<std::vector<int>> sampleGraph(const RegionInputs& in, const RegionOptions& options) {
  const std::vector<Vec3>& positions = *in.positions;
  const std::vector<int>& sampleNode = *in.sampleNode;
  const double reach = options.touchDistance * in.spacing;
  if (positions.empty()) return {};
  std::vector<std::vector<int>> graph(positions.size());
  const PointIndex index(positions);
  for (std::size_t s = 0; s < positions.size(); ++s) {
    for (int t : index.nearestK(positions[s], options.neighbours + 1)) {
      if (t == static_cast<int>(s) || (*in.geodesics)(sampleNode[s], sampleNode[t]) > reach) continue;
      graph[s].push_back(t);
      graph[t].push_back(static_cast<int>(s));
    }
  }
  for (std::vector<int>& neighbours : graph) {
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
  }
  return graph;
}

// The connected pieces of `samples` in `graph` restricted to the samples for which `inside` holds, in the order
// their first sample comes in `samples` (each piece in the order it was reached).
template <class Inside>
std::vector<std::vector<int>> connectedPieces(const std::vector<int>& samples,
                                              const std::vector<std::vector<int>>& graph, Inside inside) {
  std::vector<std::vector<int>> pieces;
  std::vector<bool> reached(graph.size(), false);
  for (int start : samples) {
    if (reached[start]) continue;
    pieces.emplace_back();
    std::vector<int> stack{start};
    reached[start] = true;
    while (!stack.empty()) {
      const int at = stack.back();
      stack.pop_back();
      pieces.back().push_back(at);
      for (int t : graph[at]) {
        if (!reached[t] && inside(t)) {
          reached[t] = true;
          stack.push_back(t);
        }
      }
    }
  }
  return pieces;
}

// The two sides of a pair orbit as the two largest pieces its samples fall into on the surface, when they are
// mirror images (most counterparts of each lie on the other's nodes) and hold most of the orbit; the other
// samples take the side that holds most of their node's samples (else the side `fallback` gives them). Empty
// if the orbit is not cut so.
std::vector<int> sidesByPieces(const std::vector<int>& members, const RegionInputs& in,
                               const std::vector<std::vector<int>>& graph, const std::vector<int>& fallback) {
  std::map<int, int> local;  // sample → position in members
  for (std::size_t k = 0; k < members.size(); ++k) local[members[k]] = static_cast<int>(k);
  const std::vector<std::vector<int>> pieces =
      connectedPieces(members, graph, [&](int t) { return local.count(t) != 0; });
  std::vector<int> piece(members.size(), -1);
  std::vector<std::size_t> size;
  for (const std::vector<int>& samples : pieces) {
    for (int sample : samples) piece[local.at(sample)] = static_cast<int>(size.size());
    size.push_back(samples.size());
  }
  if (size.size() < 2) return {};
  std::vector<int> order(size.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return size[a] > size[b] || (size[a] == size[b] && a < b); });
  const int a = order[0];
  const int b = order[1];
  if (static_cast<double>(size[a] + size[b]) < 0.8 * static_cast<double>(members.size()) ||
      static_cast<double>(size[b]) < 0.5 * static_cast<double>(size[a]))
    return {};
  // Nodes of each piece; the counterparts of a's samples must lie mostly on b's nodes and the other way round.
  std::map<int, std::array<int, 2>> nodeCount;  // node → samples of a, of b
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (piece[k] == a) ++nodeCount[(*in.sampleNode)[members[k]]][0];
    if (piece[k] == b) ++nodeCount[(*in.sampleNode)[members[k]]][1];
  }
  std::array<int, 2> crossing{0, 0};
  std::array<int, 2> linked{0, 0};
  for (std::size_t k = 0; k < members.size(); ++k) {
    const int side = piece[k] == a ? 0 : piece[k] == b ? 1 : -1;
    const int pn = (*in.partnerNode)[members[k]];
    if (side < 0 || pn < 0) continue;
    ++linked[side];
    const auto it = nodeCount.find(pn);
    if (it != nodeCount.end() && it->second[1 - side] > it->second[side]) ++crossing[side];
  }
  if (linked[0] == 0 || linked[1] == 0 || crossing[0] < 0.5 * linked[0] || crossing[1] < 0.5 * linked[1]) return {};
  std::vector<int> side(members.size());
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (piece[k] == a || piece[k] == b) {
      side[k] = piece[k] == a ? 0 : 1;
      continue;
    }
    const auto it = nodeCount.find((*in.sampleNode)[members[k]]);
    if (it != nodeCount.end() && it->second[0] != it->second[1]) {
      side[k] = it->second[0] > it->second[1] ? 0 : 1;
    } else {
      side[k] = fallback.empty() ? 0 : fallback[k];
    }
  }
  return side;
}

// Per cluster, the root of the orbit it belongs to: clusters of the same kind that touch are joined.
void joinTouching(const std::vector<std::vector<int>>& members, const std::vector<bool>& pair,
                  const std::vector<int>& labels, const std::vector<std::vector<int>>& graph,
                  const RegionOptions& options, std::vector<int>& parent) {
  const std::size_t clusters = members.size();
  std::vector<std::map<int, int>> touching(clusters);  // cluster a → other cluster b → a's samples next to b
  for (std::size_t a = 0; a < clusters; ++a) {
    for (int s : members[a]) {
      std::set<int> seen;
      for (int t : graph[s]) {
        const int b = labels[t];
        if (b >= 0 && b != static_cast<int>(a) && seen.insert(b).second) ++touching[a][b];
      }
    }
  }
  for (std::size_t a = 0; a < clusters; ++a) {
    for (const auto& [b, count] : touching[a]) {
      if (pair[a] != pair[b]) continue;
      const double smaller = static_cast<double>(std::min(members[a].size(), members[b].size()));
      const int back = touching[b].count(static_cast<int>(a)) != 0 ? touching[b].at(static_cast<int>(a)) : 0;
      if (static_cast<double>(std::max(count, back)) >= options.touchShare * smaller) {
        unite(parent, static_cast<int>(a), b);
      }
    }
  }
}

// Splits each piece into its connected parts on the surface (`graph` restricted to the piece); returns the
// parts' members and rewrites `pieceOf` to part indices. `pieceOfPart` gets each part's piece.
std::vector<std::vector<int>> connectedParts(const std::vector<std::vector<int>>& pieces,
                                             const std::vector<std::vector<int>>& graph, std::vector<int>& pieceOf,
                                             std::vector<int>& pieceOfPart) {
  std::vector<std::vector<int>> parts;
  std::vector<int> partOf(pieceOf.size(), -1);
  for (std::size_t piece = 0; piece < pieces.size(); ++piece) {
    for (std::vector<int>& part :
         connectedPieces(pieces[piece], graph, [&](int t) { return pieceOf[t] == static_cast<int>(piece); })) {
      std::sort(part.begin(), part.end());
      for (int s : part) partOf[s] = static_cast<int>(parts.size());
      pieceOfPart.push_back(static_cast<int>(piece));
      parts.push_back(std::move(part));
    }
  }
  for (std::size_t s = 0; s < pieceOf.size(); ++s) pieceOf[s] = partOf[s];
  return parts;
}

// Joins the parts of one piece that the symmetric map links: a fifth of one's samples have their counterpart on
// the nodes of the other (the left and the right arm of one cluster).
void joinMirrored(const std::vector<std::vector<int>>& parts, const std::vector<int>& pieceOfPart,
                  const RegionInputs& in, std::vector<int>& parent) {
  std::map<std::pair<int, int>, std::set<int>> partsOnNode;  // (piece, node) → parts
  for (std::size_t part = 0; part < parts.size(); ++part) {
    for (int s : parts[part]) partsOnNode[{pieceOfPart[part], (*in.sampleNode)[s]}].insert(static_cast<int>(part));
  }
  for (std::size_t part = 0; part < parts.size(); ++part) {
    std::map<int, int> links;
    int mapped = 0;
    for (int s : parts[part]) {
      const int pn = (*in.partnerNode)[s];
      if (pn < 0) continue;
      ++mapped;
      const auto it = partsOnNode.find({pieceOfPart[part], pn});
      if (it == partsOnNode.end()) continue;
      for (int other : it->second) {
        if (other != static_cast<int>(part)) ++links[other];
      }
    }
    for (const auto& [other, count] : links) {
      if (count >= 0.2 * mapped) unite(parent, static_cast<int>(part), other);
    }
  }
}

// Moves the small pieces of each region that its own samples do not connect to its largest piece into the region
// they touch most. Returns the number of samples moved.
std::size_t joinFragments(RegionResult& result, const std::vector<std::vector<int>>& graph,
                          const RegionOptions& options) {
  std::vector<int>& regionOf = result.regionOfSample;
  std::vector<std::pair<std::vector<int>, int>> moves;  // piece, target region
  // An orbit too small to be a part of the shape (a few samples cut off by the kinds' boundary) is a fragment
  // as a whole.
  std::vector<std::size_t> orbitSize(static_cast<std::size_t>(result.clusterCount), 0);
  for (const Region& region : result.regions) orbitSize[region.cluster] += region.samples.size();
  const double tiny = options.minOrbitShare * static_cast<double>(regionOf.size());
  for (const Region& region : result.regions) {
    const bool wholeFragment = static_cast<double>(orbitSize[region.cluster]) < tiny;
    // Connected pieces of the region through its own samples.
    const std::vector<std::vector<int>> pieces =
        connectedPieces(region.samples, graph, [&](int t) { return regionOf[t] == region.id; });
    if (pieces.size() < 2 && !wholeFragment) continue;
    std::size_t largest = 0;
    for (std::size_t k = 1; k < pieces.size(); ++k) {
      if (pieces[k].size() > pieces[largest].size()) largest = k;
    }
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      if (!wholeFragment && (k == largest || static_cast<double>(pieces[k].size()) >=
                                                 options.fragmentShare * static_cast<double>(pieces[largest].size())))
        continue;
      std::map<int, int> contacts;  // other region → links
      for (int s : pieces[k]) {
        for (int t : graph[s]) {
          const int other = regionOf[t];
          if (other >= 0 && wholeFragment && result.regions[other].cluster == region.cluster)
            continue;  // a small orbit goes as a whole: not into its own partner region
          if (other >= 0 && result.regions[other].cluster != region.cluster &&
              static_cast<double>(orbitSize[result.regions[other].cluster]) < tiny)
            continue;  // not into another fragment
          if (other >= 0 && other != region.id) ++contacts[other];
        }
      }
      int target = -1;
      int most = 0;
      for (const auto& [other, links] : contacts) {
        if (links > most) {
          most = links;
          target = other;
        }
      }
      if (target >= 0) moves.emplace_back(pieces[k], target);
    }
  }
  std::size_t moved = 0;
  for (const auto& [samples, target] : moves) {
    for (int s : samples) regionOf[s] = target;
    moved += samples.size();
  }
  if (moved == 0) return 0;
  for (Region& region : result.regions) region.samples.clear();
  for (std::size_t s = 0; s < regionOf.size(); ++s) {
    if (regionOf[s] >= 0) result.regions[regionOf[s]].samples.push_back(static_cast<int>(s));
  }
  // Drop the regions (and orbits) left empty, renumbering the rest in order; a pair that lost one side keeps
  // the other as a self-symmetric region.
  std::vector<int> newId(result.regions.size(), -1);
  std::vector<int> newCluster(static_cast<std::size_t>(result.clusterCount), -1);
  std::vector<Region> kept;
  std::vector<std::vector<int>> keptMerged;
  for (const Region& region : result.regions) {
    if (region.samples.empty()) continue;
    newId[region.id] = static_cast<int>(kept.size());
    if (newCluster[region.cluster] < 0) {
      newCluster[region.cluster] = static_cast<int>(keptMerged.size());
      keptMerged.push_back(result.mergedClusters[region.cluster]);
    }
    kept.push_back(region);
  }
  for (Region& region : kept) {
    region.id = newId[region.id];
    region.cluster = newCluster[region.cluster];
    region.partner = region.partner >= 0 ? newId[region.partner] : -1;
    if (region.partner < 0) region.kind = RegionKind::Self;
  }
  for (int& region : regionOf) region = region >= 0 ? newId[region] : -1;
  result.regions = std::move(kept);
  result.mergedClusters = std::move(keptMerged);
  result.clusterCount = static_cast<int>(result.mergedClusters.size());
  return moved;
}

}  // namespace

std::vector<int> fillUnlabelled(const std::vector<int>& labels, const std::vector<int>& sampleNode,
                                const std::vector<Vec3>& samples, const Eigen::MatrixXd& geodesics) {
  std::vector<int> filled = labels;
  std::vector<int> labelled;
  for (std::size_t s = 0; s < labels.size(); ++s) {
    if (labels[s] >= 0) labelled.push_back(static_cast<int>(s));
  }
  if (labelled.empty()) return filled;
  for (std::size_t s = 0; s < labels.size(); ++s) {
    if (labels[s] >= 0) continue;
    double bestGeodesic = std::numeric_limits<double>::infinity();
    double bestEuclidean = std::numeric_limits<double>::infinity();
    for (int t : labelled) {
      const double g = geodesics(sampleNode[s], sampleNode[t]);
      const double e = (samples[s] - samples[t]).squaredNorm();
      if (g < bestGeodesic || (g == bestGeodesic && e < bestEuclidean)) {
        bestGeodesic = g;
        bestEuclidean = e;
        filled[s] = labels[t];
      }
    }
  }
  return filled;
}

std::vector<int> nearestCoreSamples(int coreCount, const std::vector<Vec3>& samples, const std::vector<int>& sampleNode,
                                    const Skeleton& skeleton, int candidates) {
  const int m = static_cast<int>(samples.size());
  std::vector<int> core(static_cast<std::size_t>(m));
  std::iota(core.begin(), core.end(), 0);
  if (coreCount <= 0 || coreCount >= m) return core;
  std::vector<std::vector<int>> neighbours(skeleton.nodes.size());
  for (const auto& [a, b] : skeleton.edges) {
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  }
  const std::vector<Vec3> corePositions(samples.begin(), samples.begin() + coreCount);
  const PointIndex index(corePositions);
  ParallelFailure failure;
#pragma omp parallel for schedule(dynamic, 256)
  for (int s = coreCount; s < m; ++s) {
    failure.run([&] {
      const std::vector<int> nearest = index.nearestK(samples[s], candidates);
      const int node = sampleNode[s];
      const auto& adjacent = neighbours[node];
      core[s] = nearest.front();
      for (int c : nearest) {
        const int other = sampleNode[c];
        if (other == node || std::find(adjacent.begin(), adjacent.end(), other) != adjacent.end()) {
          core[s] = c;
          break;
        }
      }
    });
  }
  failure.rethrow();
  return core;
}

RegionResult extractRegions(const RegionInputs& in, const RegionOptions& options) {
  RegionResult result;
  const auto& labels = *in.labels;
  result.regionOfSample.assign(labels.size(), -1);
  result.clusterOfSample.assign(labels.size(), -1);
  const int clusters = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  std::vector<std::vector<int>> members(std::max(clusters, 0));
  for (std::size_t s = 0; s < labels.size(); ++s) {
    if (labels[s] >= 0) members[labels[s]].push_back(static_cast<int>(s));
  }
  // §3, Fig. 1(4): a cluster is a pair when most of its samples have their counterpart far along the skeleton.
  const double far = options.farDistance * in.spacing;
  auto isFar = [&](int s) {
    const int pn = (*in.partnerNode)[s];
    return pn >= 0 && (*in.geodesics)((*in.sampleNode)[s], pn) > far;
  };
  std::vector<bool> pair(members.size(), false);
  for (std::size_t c = 0; c < members.size(); ++c) {
    const auto farCount = std::count_if(members[c].begin(), members[c].end(), isFar);
    pair[c] = !members[c].empty() && farCount >= options.pairShare * static_cast<double>(members[c].size());
  }
  const bool connect = in.positions != nullptr && in.positions->size() == labels.size() &&
                       (options.mergeTouching || options.fragmentShare > 0 || options.minOrbitShare > 0);
  const std::vector<std::vector<int>> graph = connect ? sampleGraph(in, options) : std::vector<std::vector<int>>{};
  // Merging works on pieces of one kind: a spectral cluster that holds both mirrored samples (a limb) and
  // self-symmetric ones (a strip of the trunk next to it) is cut in two first, each sample by its own counterpart
  // (a sample without one takes its cluster's kind), so that the kinds' boundary is where orbits meet.
  std::vector<int> pieceOf = labels;                // sample → piece
  std::vector<int> clusterOfPiece(members.size());  // piece → spectral cluster
  std::iota(clusterOfPiece.begin(), clusterOfPiece.end(), 0);
  std::vector<bool> piecePair = pair;
  std::vector<std::vector<int>> pieceMembers = members;
  if (connect && options.mergeTouching) {
    std::map<std::pair<int, bool>, int> index;
    pieceMembers.clear();
    clusterOfPiece.clear();
    piecePair.clear();
    for (std::size_t s = 0; s < labels.size(); ++s) {
      if (labels[s] < 0) continue;
      const int sample = static_cast<int>(s);
      const bool kind = (*in.partnerNode)[s] >= 0 ? isFar(sample) : static_cast<bool>(pair[labels[s]]);
      const auto [it, added] = index.emplace(std::make_pair(labels[s], kind), static_cast<int>(pieceMembers.size()));
      if (added) {
        pieceMembers.emplace_back();
        clusterOfPiece.push_back(labels[s]);
        piecePair.push_back(kind);
      }
      pieceOf[s] = it->second;
      pieceMembers[it->second].push_back(sample);
    }
  }
  std::vector<int> root(pieceMembers.size());
  std::iota(root.begin(), root.end(), 0);
  if (connect && options.mergeTouching) {
    // A piece that falls apart on the surface is as many orbits as the symmetric map does not link (a cluster
    // holding both the arms and the legs), then pieces of one kind that touch are joined.
    std::vector<int> pieceOfPart;
    pieceMembers = connectedParts(pieceMembers, graph, pieceOf, pieceOfPart);
    std::vector<int> partCluster;
    std::vector<bool> partPair;
    for (int piece : pieceOfPart) {
      partCluster.push_back(clusterOfPiece[piece]);
      partPair.push_back(piecePair[piece]);
    }
    clusterOfPiece = std::move(partCluster);
    piecePair = std::move(partPair);
    std::vector<int> parent(pieceMembers.size());
    std::iota(parent.begin(), parent.end(), 0);
    joinMirrored(pieceMembers, pieceOfPart, in, parent);
    joinTouching(pieceMembers, piecePair, pieceOf, graph, options, parent);
    root.resize(pieceMembers.size());
    for (std::size_t piece = 0; piece < pieceMembers.size(); ++piece)
      root[piece] = findRoot(parent, static_cast<int>(piece));
  }
  // Orbits numbered in the order of their first sample, so ids do not depend on the spectral labels' order.
  std::vector<std::vector<int>> orbitMembers;
  std::vector<bool> orbitPair;
  std::map<int, int> orbitOfRoot;
  for (std::size_t s = 0; s < labels.size(); ++s) {
    if (labels[s] < 0) continue;
    const int piece = pieceOf[s];
    const auto [it, added] = orbitOfRoot.emplace(root[piece], static_cast<int>(orbitMembers.size()));
    if (added) {
      orbitMembers.emplace_back();
      orbitPair.push_back(piecePair[piece]);
      result.mergedClusters.emplace_back();
    }
    orbitMembers[it->second].push_back(static_cast<int>(s));
  }
  for (std::size_t piece = 0; piece < pieceMembers.size(); ++piece) {
    if (pieceMembers[piece].empty()) continue;
    auto& merged = result.mergedClusters[orbitOfRoot.at(root[piece])];
    merged.push_back(clusterOfPiece[piece]);
  }
  for (auto& merged : result.mergedClusters) {
    std::sort(merged.begin(), merged.end());
    merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
  }
  result.clusterCount = static_cast<int>(orbitMembers.size());
  auto addRegion = [&](int cluster, RegionKind kind, std::vector<int> samples) {
    Region region;
    region.id = static_cast<int>(result.regions.size());
    region.kind = kind;
    region.cluster = cluster;
    std::sort(samples.begin(), samples.end());
    for (int s : samples) result.regionOfSample[s] = region.id;
    region.samples = std::move(samples);
    result.regions.push_back(std::move(region));
    return static_cast<int>(result.regions.size()) - 1;
  };
  for (int o = 0; o < result.clusterCount; ++o) {
    const auto& group = orbitMembers[o];
    const bool isPair = orbitPair[o];
    std::vector<int> side = isPair ? splitSides(group, in) : std::vector<int>{};
    if (isPair && connect) {
      std::vector<int> pieces = sidesByPieces(group, in, graph, side);
      if (!pieces.empty()) side = std::move(pieces);
    }
    if (side.empty()) {
      addRegion(o, RegionKind::Self, group);
      continue;
    }
    std::vector<int> first;
    std::vector<int> second;
    for (std::size_t k = 0; k < group.size(); ++k) (side[k] == 0 ? first : second).push_back(group[k]);
    // The side holding the smallest sample index comes first, so ids are stable.
    if (second.front() < first.front()) std::swap(first, second);
    const int a = addRegion(o, RegionKind::Pair, std::move(first));
    const int b = addRegion(o, RegionKind::Pair, std::move(second));
    result.regions[a].partner = b;
    result.regions[b].partner = a;
  }
  if (connect && (options.fragmentShare > 0 || options.minOrbitShare > 0))
    result.movedFragmentSamples = joinFragments(result, graph, options);
  for (std::size_t s = 0; s < labels.size(); ++s) {
    const int region = result.regionOfSample[s];
    if (region >= 0) result.clusterOfSample[s] = result.regions[region].cluster;
  }
  return result;
}

}  // namespace symskel::core
