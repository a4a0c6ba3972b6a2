#include "symskel/core/params.h"

#include "symskel/core/error.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <sstream>

namespace symskel::core {

Params paperParams() {
  Params p;
  p.support.domain = SupportDomain::AllPairs;
  p.support.deviation = DeviationForm::Signed;
  p.vote.threshold = 0.1;
  p.vote.rowRatio = 0;
  p.vote.consistencyShare = 0;
  p.vote.detectAxis = false;
  p.completion.minMappedShare = 2;       // §4.6 pairs by the voted node pairs only
  p.completion.mappedTransport = false;  // and carries along the skeleton
  p.completion.maxResidual = 0;          // and keeps whatever ICP gives
  p.scm.neighbourhood = Neighbourhood::Knn;
  p.scm.pairSource = ScmPairSource::Electors;
  p.scm.blending = Blending::Paper;
  p.scm.sigma = 0.01;
  p.scm.axisPairs = false;
  p.scm.maxSamples = 0;
  p.pointMap.method = PointMapMethod::ScmArgmax;
  p.spectral.normalise = false;
  p.spectral.rowNormalise = false;
  p.spectral.fillUncovered = false;
  p.spectral.fewestOnTies = false;
  p.spectral.maxClusters = 10;
  p.regions.mergeTouching = false;
  p.regions.fragmentShare = 0;
  p.regions.minOrbitShare = 0;
  return p;
}

Params presetParams(std::string_view name) {
  if (name == "default") return Params{};
  if (name == "paper") return paperParams();
  throw ParameterError("unknown preset " + quotedExcerpt(name) + "; expected 'default' or 'paper'");
}

namespace {

template <class Access>
ParamInfo doubleParam(std::string name, std::string unit, std::string section, std::string description,
                      std::string paper, double min, double max, Access access) {
  ParamInfo info{std::move(name),
                 ParamType::Double,
                 std::move(unit),
                 std::move(section),
                 std::move(description),
                 std::move(paper),
                 {},
                 min,
                 max,
                 {},
                 {}};
  info.get = [access](const Params& p) { return ParamValue{access(const_cast<Params&>(p))}; };
  info.set = [access](Params& p, const ParamValue& v) { access(p) = std::get<double>(v); };
  return info;
}

template <class Access>
ParamInfo intParam(std::string name, std::string unit, std::string section, std::string description, std::string paper,
                   double min, double max, Access access) {
  ParamInfo info{std::move(name),
                 ParamType::Int,
                 std::move(unit),
                 std::move(section),
                 std::move(description),
                 std::move(paper),
                 {},
                 min,
                 max,
                 {},
                 {}};
  using Field = std::remove_reference_t<decltype(access(std::declval<Params&>()))>;
  info.get = [access](const Params& p) { return ParamValue{static_cast<long long>(access(const_cast<Params&>(p)))}; };
  info.set = [access](Params& p, const ParamValue& v) { access(p) = static_cast<Field>(std::get<long long>(v)); };
  return info;
}

template <class Access>
ParamInfo boolParam(std::string name, std::string section, std::string description, std::string paper, Access access) {
  ParamInfo info{std::move(name),
                 ParamType::Bool,
                 "",
                 std::move(section),
                 std::move(description),
                 std::move(paper),
                 {},
                 0,
                 1,
                 {},
                 {}};
  info.get = [access](const Params& p) { return ParamValue{static_cast<bool>(access(const_cast<Params&>(p)))}; };
  info.set = [access](Params& p, const ParamValue& v) { access(p) = std::get<bool>(v); };
  return info;
}

/// `choices[k]` names the enum value k.
template <class Access>
ParamInfo choiceParam(std::string name, std::string section, std::string description, std::string paper,
                      std::vector<std::string> choices, Access access) {
  ParamInfo info{std::move(name),
                 ParamType::Choice,
                 "",
                 std::move(section),
                 std::move(description),
                 std::move(paper),
                 choices,
                 0,
                 static_cast<double>(choices.size() - 1),
                 {},
                 {}};
  using Enum = std::remove_reference_t<decltype(access(std::declval<Params&>()))>;
  info.get = [access, choices](const Params& p) {
    return ParamValue{choices[static_cast<std::size_t>(access(const_cast<Params&>(p)))]};
  };
  info.set = [access, choices](Params& p, const ParamValue& v) {
    const auto it = std::find(choices.begin(), choices.end(), std::get<std::string>(v));
    access(p) = static_cast<Enum>(it - choices.begin());
  };
  return info;
}

}  // namespace

std::vector<ParamInfo> parameterTable() {
  constexpr double kBig = 1e9;
  std::vector<ParamInfo> t;
  // Skeleton extraction (Cao et al. 2010), for clouds without a skeleton.
  t.push_back(intParam("skeleton.neighbours", "points", "Cao 2010 §3.1", "k of the kNN from which each 1-ring is built",
                       "silent (code: 0.012·#points, 8..30)", 4, 64,
                       [](Params& p) -> int& { return p.extraction.contraction.neighbours; }));
  t.push_back(doubleParam("skeleton.initial_contraction", "÷ mean 1-ring edge", "Cao 2010 §3.2",
                          "initial contraction weight W_L^0", "code: 0.2", 1e-4, 100,
                          [](Params& p) -> double& { return p.extraction.contraction.initialContraction; }));
  t.push_back(doubleParam("skeleton.attraction", "", "Cao 2010 §3.2", "initial attraction weight W_H^0", "1", 1e-4, 100,
                          [](Params& p) -> double& { return p.extraction.contraction.attraction; }));
  t.push_back(doubleParam("skeleton.contraction_growth", "", "Cao 2010 §3.2", "s_L, growth of W_L per iteration", "3",
                          1.01, 20, [](Params& p) -> double& { return p.extraction.contraction.contractionGrowth; }));
  t.push_back(intParam("skeleton.iterations", "", "Cao 2010 §3.2", "contraction iterations at most", "code: 20", 1, 200,
                       [](Params& p) -> int& { return p.extraction.contraction.maxIterations; }));
  t.push_back(doubleParam("skeleton.area_ratio", "", "Cao 2010 §3.2",
                          "stop when the 1-ring areas fall below this share of the initial", "1e-6", 1e-12, 0.5,
                          [](Params& p) -> double& { return p.extraction.contraction.areaRatio; }));
  t.push_back(doubleParam("skeleton.sample_radius", "× bbox diagonal", "Cao 2010 §4",
                          "radius of the farthest-point ball sampling of the contracted points", "0.02", 1e-3, 0.5,
                          [](Params& p) -> double& { return p.extraction.thinning.sampleRadius; }));
  t.push_back(doubleParam("skeleton.prune_length", "× bbox diagonal", "—",
                          "terminal branches shorter than this are removed (0: keep all, as the paper)", "—", 0, 0.5,
                          [](Params& p) -> double& { return p.extraction.thinning.pruneLength; }));
  t.push_back(doubleParam("skeleton.twig_reach", "× junction radius", "—",
                          "terminal branches whose points stay within this of their junction are removed (0: keep all)",
                          "—", 0, 10, [](Params& p) -> double& { return p.extraction.thinning.twigReach; }));
  t.push_back(boolParam("skeleton.recentre", "Cao 2010 §4", "move each node to the centre of its original points", "on",
                        [](Params& p) -> bool& { return p.extraction.recentre; }));
  t.push_back(boolParam("skeleton.repair_junctions", "—",
                        "move junctions to the centre of their inscribed ball, cut bones that leave the shape",
                        "off (not in Cao 2010)", [](Params& p) -> bool& { return p.extraction.repairJunctions; }));
  t.push_back(doubleParam("skeleton.junction_reach", "× local radius", "—",
                          "how far along its bones a junction's new centre is sought", "—", 0, 10,
                          [](Params& p) -> double& { return p.extraction.junctions.searchReach; }));
  t.push_back(doubleParam("skeleton.junction_share", "× chain length", "—",
                          "a junction moves at most this share of the chain to its nearest junction", "—", 1e-3, 0.5,
                          [](Params& p) -> double& { return p.extraction.junctions.junctionShare; }));
  t.push_back(intParam("skeleton.seed", "", "—", "seed choosing the first ball of the sampling (and the subset)", "—",
                       0, kBig, [](Params& p) -> std::uint64_t& { return p.extraction.seed; }));
  t.push_back(intParam("skeleton.max_points", "points", "—",
                       "a larger cloud is skeletonised from this many random points (0: all, as Cao 2010)",
                       "— (all points)", 0, kBig, [](Params& p) -> int& { return p.extraction.maxPoints; }));
  t.push_back(intParam("skeleton.candidates", "skeletons", "—",
                       "contraction skeletons extracted with consecutive seeds; each is detected and one is kept "
                       "(skeleton.choice)",
                       "— (one)", 1, 20, [](Params& p) -> int& { return p.extraction.candidates; }));
  t.push_back(doubleParam("skeleton.agreement_radius", "× principal diagonal", "—",
                          "two detections agree on a sample whose partners lie within this", "—", 1e-4, 1,
                          [](Params& p) -> double& { return p.extraction.agreementRadius; }));
  t.push_back(boolParam("skeleton.level_set", "—",
                        "also a level-set skeleton (Reeb graph of the average geodesic distance) among the candidates",
                        "— (the contraction only)", [](Params& p) -> bool& { return p.extraction.levelSet; }));
  t.push_back(boolParam("skeleton.mean_curvature", "—",
                        "for a closed mesh, also its mean curvature skeleton (CGAL) among the candidates (off: it "
                        "fools the confidence, docs/results.md)",
                        "— (the contraction only)", [](Params& p) -> bool& { return p.extraction.meanCurvature; }));
  t.push_back(choiceParam("skeleton.choice", "—", "how the kept candidate is chosen: its map's confidence or agreement",
                          "— (one skeleton)", {"confidence", "agreement"},
                          [](Params& p) -> SkeletonChoiceRule& { return p.extraction.choice; }));
  t.push_back(intParam("skeleton.level_neighbours", "points", "—",
                       "k of the kNN graph of the level-set skeleton's geodesics", "—", 3, 64,
                       [](Params& p) -> int& { return p.extraction.levelSetOptions.neighbours; }));
  t.push_back(intParam("skeleton.level_sources", "points", "—",
                       "farthest-point sources of the average geodesic distance", "—", 1, 1024,
                       [](Params& p) -> int& { return p.extraction.levelSetOptions.sources; }));
  t.push_back(doubleParam("skeleton.level_width", "× principal diagonal", "—",
                          "width of one level of the average geodesic distance", "—", 1e-4, 0.5,
                          [](Params& p) -> double& { return p.extraction.levelSetOptions.levelWidth; }));
  t.push_back(doubleParam("skeleton.level_twig_reach", "× junction radius", "—",
                          "level-set branches whose points stay within this of their junction (and that span at most "
                          "skeleton.level_twig_levels levels) are removed",
                          "—", 0, 10, [](Params& p) -> double& { return p.extraction.levelSetOptions.twigReach; }));
  t.push_back(
      doubleParam("skeleton.level_twig_levels", "levels", "—",
                  "level-set branches spanning at most this many levels (and within the twig reach) are removed", "—",
                  0, 1000, [](Params& p) -> double& { return p.extraction.levelSetOptions.twigLevels; }));
  t.push_back(intParam("skeleton.level_min_points", "points", "—",
                       "a level's component with fewer points joins its best-connected neighbour", "—", 1, 1000000,
                       [](Params& p) -> int& { return p.extraction.levelSetOptions.minimumPoints; }));
  t.push_back(boolParam("refine.decimate", "§3.1",
                        "drop chain nodes closer than h of an over-dense skeleton before inserting nodes",
                        "— (§3.1 asks adjacent nodes about h apart; its skeletons only needed insertion)",
                        [](Params& p) -> bool& { return p.refine.decimate; }));
  t.push_back(doubleParam("refine.spacing", "× max path length", "§3.1", "node spacing h of the refined skeleton",
                          "0.01", 1e-4, 0.5, [](Params& p) -> double& { return p.refine.spacingFraction; }));
  t.push_back(intParam("sampling.count", "samples", "§3.1, §4.4", "M, farthest point samples of the cloud",
                       "about 2000", 2, 10000000, [](Params& p) -> int& { return p.sampling.sampleCount; }));
  t.push_back(intParam("sampling.seed", "", "§3.1", "seed choosing the first farthest point sample", "—", 0, kBig,
                       [](Params& p) -> std::uint64_t& { return p.sampling.seed; }));
  t.push_back(boolParam("similarity.enabled", "§3.3.1", "apply the Similarity filter", "on",
                        [](Params& p) -> bool& { return p.similarity.enabled; }));
  t.push_back(doubleParam("similarity.threshold", "× SDFmax", "§3.3.1",
                          "pairs pass if their approximate SDFs differ by less than this", "0.05", 0, 10,
                          [](Params& p) -> double& { return p.similarity.threshold; }));
  t.push_back(boolParam("branch.enabled", "§3.3.2", "drop pairs of nodes on the same branch", "on",
                        [](Params& p) -> bool& { return p.branch.enabled; }));
  t.push_back(boolParam("profile.enabled", "§3.3.3", "apply the Distance-Profile filter", "on",
                        [](Params& p) -> bool& { return p.profile.enabled; }));
  t.push_back(doubleParam("profile.threshold", "× max profile difference", "§3.3.3",
                          "pairs pass if their terminal distance profiles differ by less than this", "0.1", 0, 10,
                          [](Params& p) -> double& { return p.profile.threshold; }));
  t.push_back(boolParam("support.enabled", "§3.3.4", "apply the Symmetry-Support filter", "on",
                        [](Params& p) -> bool& { return p.support.enabled; }));
  t.push_back(doubleParam("support.fraction", "× C(N,2)", "§3.3.4",
                          "p_d: pairs pass with more supporting pairs than this fraction of all node pairs",
                          "0.0001 (0.01%)", 0, 1, [](Params& p) -> double& { return p.support.fraction; }));
  t.push_back(doubleParam("support.tolerance", "× node spacing h", "§3.3.4, Eq. 1",
                          "ε for the distance equalities of Eq. 1", "silent", 0, 100,
                          [](Params& p) -> double& { return p.support.tolerance; }));
  t.push_back(choiceParam("support.domain", "§3.3.4", "node pairs the support is counted among", "silent (all pairs)",
                          {"survivors", "all"}, [](Params& p) -> SupportDomain& { return p.support.domain; }));
  t.push_back(choiceParam("support.deviation", "Eq. 2", "pair distance of the intrinsic deviation",
                          "signed (as printed)", {"absolute", "signed"},
                          [](Params& p) -> DeviationForm& { return p.support.deviation; }));
  t.push_back(doubleParam("vote.threshold", "× max votes", "§3.4", "symmetric node pairs have more votes than this",
                          "0.1", 0, 1, [](Params& p) -> double& { return p.vote.threshold; }));
  t.push_back(doubleParam("vote.row_ratio", "× row maximum", "beyond §3.4",
                          "a symmetric pair also needs this share of the largest vote of both its nodes' rows",
                          "0 (off)", 0, 1, [](Params& p) -> double& { return p.vote.rowRatio; }));
  t.push_back(
      doubleParam("vote.consistency_share", "share of pairs", "beyond §3.4, Eq. 1",
                  "a symmetric pair must satisfy Eq. 1 with this share of as many pairs as the best-agreeing pair",
                  "0 (off)", 0, 1, [](Params& p) -> double& { return p.vote.consistencyShare; }));
  t.push_back(doubleParam("vote.consistency_tolerance", "× node spacing h", "beyond §3.4, Eq. 1",
                          "ε of Eq. 1 for the consistency test", "—", 0, 100,
                          [](Params& p) -> double& { return p.vote.consistencyTolerance; }));
  t.push_back(boolParam("vote.axis", "beyond §3.4", "detect axis nodes (self-symmetric {n,n} pairs)", "off",
                        [](Params& p) -> bool& { return p.vote.detectAxis; }));
  t.push_back(doubleParam("vote.axis_tolerance", "× node spacing h", "beyond §3.4",
                          "an axis node is this equidistant from both nodes of a symmetric pair", "—", 0, 100,
                          [](Params& p) -> double& { return p.vote.axisTolerance; }));
  t.push_back(doubleParam("vote.axis_share", "share of pairs", "beyond §3.4",
                          "an axis node is equidistant from at least this share of the symmetric pairs", "—", 0, 1,
                          [](Params& p) -> double& { return p.vote.axisShare; }));
  t.push_back(choiceParam("scm.neighbourhood", "§3.5", "how the sample neighbourhood η_p of a node is formed", "knn",
                          {"mapped", "knn"}, [](Params& p) -> Neighbourhood& { return p.scm.neighbourhood; }));
  t.push_back(intParam("scm.k", "samples", "§3.5", "k of the kNN neighbourhoods", "silent", 1, 100000,
                       [](Params& p) -> int& { return p.scm.k; }));
  t.push_back(choiceParam("scm.pairs", "§3.5, Algorithm 1", "node pairs transferred to the samples",
                          "electors (Γ_ij over Π_e)", {"symmetric", "electors"},
                          [](Params& p) -> ScmPairSource& { return p.scm.pairSource; }));
  t.push_back(choiceParam("scm.blending", "Eq. 3", "blending of the relevant node pairs' dissimilarities", "paper",
                          {"normalised", "paper"}, [](Params& p) -> Blending& { return p.scm.blending; }));
  t.push_back(doubleParam("scm.sigma", "× D_max", "§3.5", "width σ of the Gaussian kernel", "0.01", 1e-6, 100,
                          [](Params& p) -> double& { return p.scm.sigma; }));
  t.push_back(boolParam("scm.axis_pairs", "beyond §3.5", "add {n,n} for axis nodes to the SCM", "off",
                        [](Params& p) -> bool& { return p.scm.axisPairs; }));
  t.push_back(boolParam("scm.dense", "§3.5 (reference)", "build the SCM densely over all M² point pairs (slow)",
                        "on (dense)", [](Params& p) -> bool& { return p.scm.dense; }));
  t.push_back(intParam("scm.max_samples", "samples", "beyond §3.5",
                       "the SCM and the spectral analysis cover the first this many samples; each later sample takes "
                       "the cluster of its nearest one on its own or an adjacent node (0: all)",
                       "0 (all)", 0, 100000000, [](Params& p) -> int& { return p.scm.maxSamples; }));
  t.push_back(choiceParam("point_map.method", "beyond §3.5", "how each sample's counterpart is found",
                          "scm (argmax of the SCM row)", {"reflective", "scm"},
                          [](Params& p) -> PointMapMethod& { return p.pointMap.method; }));
  t.push_back(doubleParam("point_map.window", "× max path length", "beyond §3.5",
                          "geodesic window of the per-node reflection fit", "—", 1e-3, 10,
                          [](Params& p) -> double& { return p.pointMap.windowRadius; }));
  t.push_back(doubleParam("point_map.growth", "factor", "beyond §3.5", "window growth until the fit is determined", "—",
                          1.01, 10, [](Params& p) -> double& { return p.pointMap.windowGrowth; }));
  t.push_back(doubleParam("point_map.planarity", "ratio", "beyond §3.5",
                          "second/first singular value needed for a determined fit", "—", 0, 1,
                          [](Params& p) -> double& { return p.pointMap.planarity; }));
  t.push_back(doubleParam("point_map.blend_radius", "× node spacing h", "beyond §3.5",
                          "samples blend the transforms of nodes this close", "—", 0, 1000,
                          [](Params& p) -> double& { return p.pointMap.blendRadius; }));
  t.push_back(doubleParam("point_map.snap_radius", "× node spacing h", "beyond §3.5",
                          "the counterpart's node must be this close to the partner node", "—", 0, 1000,
                          [](Params& p) -> double& { return p.pointMap.snapRadius; }));
  t.push_back(boolParam("point_map.axis_plane", "beyond §3.5",
                        "an axis node's mirror plane contains the axis, its normal from the pairs' directions "
                        "(off: the least-squares reflection of the pairs)",
                        "—", [](Params& p) -> bool& { return p.pointMap.axisPlane; }));
  t.push_back(doubleParam("point_map.axis_root", "× max path length", "beyond §3.5",
                          "with axis_plane, pairs weighted by a Gaussian of this width in their distance from the "
                          "axis (0: unweighted)",
                          "—", 0, 10, [](Params& p) -> double& { return p.pointMap.axisRootScale; }));
  t.push_back(doubleParam("spectral.t", "", "§3.6", "diffusion time t of the SFE", "20", 0, 1000,
                          [](Params& p) -> double& { return p.spectral.diffusionTime; }));
  t.push_back(intParam("spectral.eigenpairs", "", "§3.6", "leading SCM eigenpairs in the SFE", "silent", 1, 500,
                       [](Params& p) -> int& { return p.spectral.eigenpairs; }));
  t.push_back(boolParam("spectral.dense", "§3.6 (reference)",
                        "dense symmetric eigensolver on the whole SCM instead of sparse Lanczos per component (slow)",
                        "on (dense)", [](Params& p) -> bool& { return p.spectral.dense; }));
  t.push_back(boolParam("spectral.normalise", "beyond §3.6", "embed D^-1/2 C D^-1/2 instead of the raw SCM", "off",
                        [](Params& p) -> bool& { return p.spectral.normalise; }));
  t.push_back(boolParam("spectral.row_normalise", "beyond §3.6", "k-means on SFE rows scaled to unit length", "off",
                        [](Params& p) -> bool& { return p.spectral.rowNormalise; }));
  t.push_back(boolParam("spectral.fill_uncovered", "beyond §3.6",
                        "samples without SCM entries join the cluster nearest along the skeleton", "off",
                        [](Params& p) -> bool& { return p.spectral.fillUncovered; }));
  t.push_back(choiceParam("spectral.count_method", "§3.6", "how the number of clusters is chosen", "self-tuning",
                          {"self-tuning", "eigengap", "manual"},
                          [](Params& p) -> ClusterCount& { return p.spectral.countMethod; }));
  t.push_back(intParam("spectral.clusters", "clusters", "§3.6", "cluster count when count_method = manual", "—", 0,
                       1000, [](Params& p) -> int& { return p.spectral.clusterCount; }));
  t.push_back(intParam("spectral.max_clusters", "clusters", "§3.6", "largest count the automatic methods consider",
                       "silent", 2, 50, [](Params& p) -> int& { return p.spectral.maxClusters; }));
  t.push_back(intParam("spectral.local_scale", "neighbours", "§3.6 [25]", "self-tuning local scale neighbour",
                       "7 (Zelnik-Manor & Perona)", 1, 1000,
                       [](Params& p) -> int& { return p.spectral.localScaleNeighbour; }));
  t.push_back(intParam("spectral.affinity_neighbours", "neighbours", "§3.6 [25]",
                       "SFE neighbours kept in the self-tuning affinity", "silent (dense)", 2, 10000,
                       [](Params& p) -> int& { return p.spectral.affinityNeighbours; }));
  t.push_back(intParam("spectral.kmeans_restarts", "", "§3.6", "k-means++ restarts", "silent", 1, 1000,
                       [](Params& p) -> int& { return p.spectral.kmeansRestarts; }));
  t.push_back(boolParam("spectral.fewest_on_ties", "beyond §3.6",
                        "self-tuning: of the counts that align best, the fewest (off: the most, as Zelnik-Manor & "
                        "Perona)",
                        "off", [](Params& p) -> bool& { return p.spectral.fewestOnTies; }));
  t.push_back(intParam("spectral.seed", "", "§3.6", "seed of k-means", "—", 0, kBig,
                       [](Params& p) -> std::uint64_t& { return p.spectral.seed; }));
  t.push_back(doubleParam("regions.pair_share", "share of samples", "§3, Fig. 1",
                          "a cluster is a pair of regions if "
                          "this share of its samples have a far counterpart",
                          "silent", 0, 1, [](Params& p) -> double& { return p.regions.pairShare; }));
  t.push_back(doubleParam("regions.far_distance", "× node spacing h", "§3, Fig. 1",
                          "a counterpart this far along the skeleton is on the other side", "silent", 0, 1000,
                          [](Params& p) -> double& { return p.regions.farDistance; }));
  t.push_back(boolParam("regions.merge", "beyond §3.6",
                        "clusters of one kind that touch along the surface are one orbit (one limb's pieces)", "off",
                        [](Params& p) -> bool& { return p.regions.mergeTouching; }));
  t.push_back(doubleParam("regions.touch_share", "share of samples", "beyond §3.6",
                          "clusters touch when this share of the smaller one's samples neighbours the other", "—", 0, 1,
                          [](Params& p) -> double& { return p.regions.touchShare; }));
  t.push_back(doubleParam("regions.touch_distance", "× node spacing h", "beyond §3.6",
                          "neighbouring samples whose nodes are farther apart along the skeleton do not touch", "—", 0,
                          1000, [](Params& p) -> double& { return p.regions.touchDistance; }));
  t.push_back(doubleParam("regions.fragment_share", "share of the largest piece", "beyond §3.6",
                          "smaller pieces of a region join the region they touch most (0: keep)", "0", 0, 1,
                          [](Params& p) -> double& { return p.regions.fragmentShare; }));
  t.push_back(doubleParam("regions.min_orbit_share", "share of samples", "beyond §3.6",
                          "smaller orbits join the regions they touch most (0: keep)", "0", 0, 1,
                          [](Params& p) -> double& { return p.regions.minOrbitShare; }));
  t.push_back(intParam("regions.neighbours", "samples", "beyond §3.6",
                       "nearest samples that make a sample's neighbourhood for touching and connectivity", "—", 1, 64,
                       [](Params& p) -> int& { return p.regions.neighbours; }));
  // The map's confidence (confidence.h; beyond the paper, which reports no confidence).
  t.push_back(intParam("confidence.neighbours", "samples", "—",
                       "each sample's distances to this many nearest samples should survive the map", "—", 1, 64,
                       [](Params& p) -> int& { return p.confidence.neighbours; }));
  t.push_back(doubleParam("confidence.distortion_floor", "× sample spacing", "—",
                          "a mean neighbour distortion up to this estimates a rate of 1", "—", 0, 10,
                          [](Params& p) -> double& { return p.confidence.distortionFloor; }));
  t.push_back(doubleParam("confidence.distortion_scale", "× sample spacing", "—",
                          "this much more distortion than the floor estimates a rate of 0 (linear in between)", "—",
                          0.01, 100, [](Params& p) -> double& { return p.confidence.distortionScale; }));
  t.push_back(doubleParam("confidence.warn_below", "estimated rate", "—",
                          "an estimated rate below this is reported as a poor map", "—", 0, 1,
                          [](Params& p) -> double& { return p.confidence.warnBelow; }));
  // §4.6 hole filling (the paper gives no values; the reasons are in completion_options.h).
  t.push_back(doubleParam("completion.band", "× hole radius", "§4.6",
                          "band around a hole whose nodes are filled and whose points are ICP's overlap", "silent", 0,
                          10, [](Params& p) -> double& { return p.completion.bandFraction; }));
  t.push_back(doubleParam("completion.min_band", "× cloud spacing", "§4.6", "the band is at least this wide", "silent",
                          0, 100, [](Params& p) -> double& { return p.completion.minBandSpacings; }));
  t.push_back(intParam("completion.min_source_points", "points", "§4.6",
                       "a source node needs this many associated points to count as intact", "silent", 1, 1e6,
                       [](Params& p) -> int& { return p.completion.minSourcePoints; }));
  t.push_back(doubleParam("completion.window", "× max path length", "§4.6",
                          "geodesic window of the mirror-plane fit around the source node", "silent", 0, 1,
                          [](Params& p) -> double& { return p.completion.windowRadius; }));
  t.push_back(doubleParam("completion.window_growth", "factor", "§4.6",
                          "the window grows by this until the node pairs in it fix the plane", "silent", 1.01, 10,
                          [](Params& p) -> double& { return p.completion.windowGrowth; }));
  t.push_back(doubleParam("completion.determinacy", "ratio", "§4.6",
                          "how firmly the node pairs must fix the mirror plane (1: pairs that agree exactly)", "silent",
                          0, 1, [](Params& p) -> double& { return p.completion.planeDeterminacy; }));
  t.push_back(doubleParam("completion.tangent", "× node spacing h", "§4.6",
                          "skeleton tangents are taken over this length", "silent", 0, 100,
                          [](Params& p) -> double& { return p.completion.tangentSpacings; }));
  t.push_back(doubleParam("completion.blend", "× node spacing h", "§4.6",
                          "σ of the Gaussian blend of the node transforms", "silent (a Gaussian kernel)", 0.01, 100,
                          [](Params& p) -> double& { return p.completion.blendSigma; }));
  t.push_back(boolParam("completion.icp", "§4.6", "refine the transported points with ICP on the overlap", "on",
                        [](Params& p) -> bool& { return p.completion.icp; }));
  t.push_back(intParam("completion.icp_iterations", "", "§4.6", "ICP iterations at most", "silent", 0, 200,
                       [](Params& p) -> int& { return p.completion.icpIterations; }));
  t.push_back(doubleParam("completion.icp_reject", "× median distance", "§4.6",
                          "ICP drops correspondences farther than this", "silent", 1, 100,
                          [](Params& p) -> double& { return p.completion.icpRejectFactor; }));
  t.push_back(doubleParam("completion.icp_tolerance", "× cloud spacing", "§4.6",
                          "ICP stops when an iteration moves the points less than this", "silent", 0, 1,
                          [](Params& p) -> double& { return p.completion.icpTolerance; }));
  t.push_back(doubleParam("completion.keep", "× cloud spacing", "§4.6",
                          "a transported point is kept where its mean distance to the input exceeds this", "silent", 0,
                          100, [](Params& p) -> double& { return p.completion.keepDistance; }));
  t.push_back(doubleParam("completion.smooth", "× cloud spacing", "§4.6", "radius of that mean", "silent", 0, 100,
                          [](Params& p) -> double& { return p.completion.smoothRadius; }));
  t.push_back(doubleParam("completion.min_gap", "× cloud spacing", "§4.6",
                          "a kept point's own distance to the input must exceed this", "silent", 0, 100,
                          [](Params& p) -> double& { return p.completion.minGap; }));
  t.push_back(boolParam("completion.mapped_transport", "beyond §4.6",
                        "carry the surface across from the hole's rim by a reflection fitted to the point map's pairs "
                        "of the rim's samples (off: along the skeleton, as printed)",
                        "off", [](Params& p) -> bool& { return p.completion.mappedTransport; }));
  t.push_back(doubleParam("completion.mapped_share", "share of samples", "beyond §4.6",
                          "a node without a voted partner takes its samples' mapped partner node when this share "
                          "agree (above 1: voted pairs only)",
                          "2 (voted pairs only)", 0, 2,
                          [](Params& p) -> double& { return p.completion.minMappedShare; }));
  t.push_back(doubleParam("completion.max_residual", "× cloud spacing", "beyond §4.6",
                          "a hole whose carried surface fits the rim with a larger ICP residual gets no points (0: "
                          "no check)",
                          "0 (no check)", 0, 100, [](Params& p) -> double& { return p.completion.maxResidual; }));
  t.push_back(doubleParam("completion.thinning", "× cloud spacing", "§4.6",
                          "Poisson-disk radius of the new points (about the cloud's density)", "silent", 0, 100,
                          [](Params& p) -> double& { return p.completion.thinning; }));
  return t;
}

ParamInfo findParameter(std::string_view name) {
  auto table = parameterTable();
  for (auto& info : table) {
    if (info.name == name) return info;
  }
  // Suggest names sharing the part before the dot, or containing the given text (a few at most).
  constexpr int kMaxSuggestions = 8;
  std::string suggestions;
  int suggested = 0;
  const std::string prefix(name.substr(0, name.find('.')));
  for (const auto& info : table) {
    if (name.empty() || suggested == kMaxSuggestions) break;
    if (info.name.rfind(prefix + ".", 0) == 0 || info.name.find(name) != std::string::npos) {
      suggestions += (suggestions.empty() ? "" : ", ") + info.name;
      ++suggested;
    }
  }
  throw ParameterError(
      "unknown parameter " + quotedExcerpt(name) +
      (suggestions.empty() ? std::string("; `symskel params` lists them all") : "; did you mean: " + suggestions));
}

ParamValue parseParameterValue(const ParamInfo& info, std::string_view text) {
  const std::string value(text);
  auto fail = [&](const std::string& expected) -> ParameterError {
    return ParameterError("parameter " + info.name + ": " + quotedExcerpt(value) + " is not " + expected);
  };
  switch (info.type) {
    case ParamType::Bool: {
      std::string lower = value;
      std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
      if (lower == "true" || lower == "1" || lower == "on" || lower == "yes") return true;
      if (lower == "false" || lower == "0" || lower == "off" || lower == "no") return false;
      throw fail("a boolean (true/false, on/off, 1/0)");
    }
    case ParamType::Int: {
      long long parsed = 0;
      const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), parsed);
      if (error == std::errc::result_out_of_range && end == value.data() + value.size()) {
        // An integer, but beyond any count: say so, with the range the parameter takes.
        const auto bound = [](double x) {
          std::array<char, 32> text{};
          return std::string(text.data(), std::to_chars(text.data(), text.data() + text.size(), x).ptr);
        };
        throw ParameterError("parameter " + info.name + ": value " + quotedExcerpt(value) + " is outside [" +
                             bound(info.min) + ", " + bound(info.max) + "]");
      }
      if (error != std::errc{} || end != value.data() + value.size() || value.empty()) throw fail("an integer");
      return parsed;
    }
    case ParamType::Double: {
      double parsed = 0;
      const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), parsed);
      if (error != std::errc{} || end != value.data() + value.size() || value.empty() || !std::isfinite(parsed)) {
        throw fail("a finite number");
      }
      return parsed;
    }
    case ParamType::Choice: {
      if (std::find(info.choices.begin(), info.choices.end(), value) != info.choices.end()) return value;
      std::string list;
      for (const auto& c : info.choices) list += (list.empty() ? "" : ", ") + c;
      throw fail("one of: " + list);
    }
  }
  throw fail("valid");
}

void setParameter(Params& params, const ParamInfo& info, const ParamValue& value) {
  auto fail = [&](const std::string& what) { return ParameterError("parameter " + info.name + ": " + what); };
  auto checkRange = [&](double v) {
    if (!(v >= info.min && v <= info.max)) {
      // The shortest form that reads back exactly: 1.0000001 must not show as the bound 1 it exceeds.
      // Whole numbers in full ([2, 10000000], not [2, 1e+07]).
      auto exact = [](double x) {
        std::array<char, 32> text{};
        const auto end = x == std::floor(x) && std::abs(x) < 1e15
                             ? std::to_chars(text.data(), text.data() + text.size(), static_cast<long long>(x)).ptr
                             : std::to_chars(text.data(), text.data() + text.size(), x).ptr;
        return std::string(text.data(), end);
      };
      throw fail("value " + exact(v) + " is outside [" + exact(info.min) + ", " + exact(info.max) + "]");
    }
  };
  switch (info.type) {
    case ParamType::Bool:
      if (!std::holds_alternative<bool>(value)) throw fail("expected a boolean");
      break;
    case ParamType::Int:
      if (!std::holds_alternative<long long>(value)) throw fail("expected an integer");
      checkRange(static_cast<double>(std::get<long long>(value)));
      break;
    case ParamType::Double:
      if (std::holds_alternative<long long>(value)) {
        setParameter(params, info, ParamValue{static_cast<double>(std::get<long long>(value))});
        return;
      }
      if (!std::holds_alternative<double>(value)) throw fail("expected a number");
      checkRange(std::get<double>(value));
      break;
    case ParamType::Choice:
      if (!std::holds_alternative<std::string>(value) ||
          std::find(info.choices.begin(), info.choices.end(), std::get<std::string>(value)) == info.choices.end()) {
        std::string list;
        for (const auto& c : info.choices) list += (list.empty() ? "" : ", ") + c;
        throw fail("expected one of: " + list);
      }
      break;
  }
  info.set(params, value);
}

void setParameter(Params& params, std::string_view name, std::string_view text) {
  const ParamInfo info = findParameter(name);
  setParameter(params, info, parseParameterValue(info, text));
}

std::string formatParameterValue(const ParamValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::string>) {
          return v;
        } else {
          // The shortest text that reads back as the same value (0.1, not 0.10000000000000001).
          std::array<char, 32> text{};
          const auto end = std::to_chars(text.data(), text.data() + text.size(), v).ptr;
          return std::string(text.data(), end);
        }
      },
      value);
}

}  // namespace symskel::core
