// `symskel sweep`: the paper's robustness experiments — Gaussian noise (Fig. 10), partial scans from a few virtual
// views (Fig. 9) and re-posed shapes (Fig. 7) — on seeded synthetic shapes and the TOSCA shapes. Every run is
// detected as `symskel detect` detects (core::detectSymmetry, with the given or an extracted skeleton) and scored
// as `symskel eval` scores (core::evaluateCorrespondence); the figures go to a table (CSV + Markdown) and plots.
#include "command.h"
#include "command_support.h"
#include "console.h"
#include "progress_line.h"
#include "report_text.h"

#include "symskel/core/error.h"
#include "symskel/core/evaluated_detection.h"
#include "symskel/core/evaluation.h"
#include "symskel/core/params.h"
#include "symskel/core/pipeline.h"
#include "symskel/core/skeleton_choice.h"
#include "symskel/core/skeleton_extraction.h"
#include "symskel/core/synthetic_shapes.h"
#include "symskel/core/virtual_scan.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/curve_plot.h"
#include "symskel/io/output.h"
#include "symskel/io/symmetry_truth.h"
#include "symskel/version.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace symskel::cli {
namespace {

namespace fs = std::filesystem;

enum class Experiment { Noise, Views, Poses, Motions };

constexpr std::array<Experiment, 4> kExperiments = {Experiment::Noise, Experiment::Views, Experiment::Poses,
                                                    Experiment::Motions};

std::string experimentName(Experiment experiment) {
  switch (experiment) {
    case Experiment::Noise:
      return "noise";
    case Experiment::Views:
      return "views";
    case Experiment::Poses:
      return "poses";
    case Experiment::Motions:
      return "motions";
  }
  return "";
}

constexpr std::array<std::string_view, 2> kSyntheticShapes = {"humanoid", "quadruped"};

struct ShapeSpec {
  std::string name;
  std::string source = "synthetic";  ///< "synthetic", "tosca" or "faust"
  fs::path mesh;                     ///< TOSCA and FAUST: DIR/NAME.off
  fs::path truth;                    ///< TOSCA and FAUST: DIR/corres/NAME.vts (with NAME.sym.vts next to it)
  [[nodiscard]] bool synthetic() const { return source == "synthetic"; }
};

/// Everything the command line decides; the defaults are those of `symskel sweep --help`.
struct SweepConfig {
  fs::path outDir;
  bool force = false;
  std::vector<ShapeSpec> shapes;
  std::vector<Experiment> experiments;
  int seeds = 3;                                         ///< seeds 1 … seeds per level
  int poses = 4;                                         ///< poses 1 … poses, plus the rest pose
  int points = 6000;                                     ///< points of a complete synthetic shape
  std::vector<double> noiseLevels = {0, 0.2, 0.5, 1.0};  ///< σ as a multiple of the mean point spacing
  std::vector<int> viewCounts = {5, 3, 2, 1};
  bool extractSynthetic = false;  ///< synthetic shapes: extract a skeleton instead of using the generator's
  bool faces = false;             ///< real shapes: the extraction is given the mesh's faces (complete inputs only)
  double jitter = 0;              ///< motions: Gaussian jitter after the motion, σ × the principal-box diagonal
  core::Params params;
  std::string paramsLabel = "default";  ///< the preset, and whether a file or --set changed it
  bool quiet = false;
};

/// One run: a shape, perturbed by one experiment's level, from one seed.
struct RunSpec {
  std::size_t shape = 0;  ///< into SweepConfig::shapes
  Experiment experiment = Experiment::Noise;
  double noise = 0;    ///< σ / mean spacing
  int views = 0;       ///< 0: complete
  int pose = -1;       ///< Poses: 0 the symmetric rest pose, k > 0 the asymmetric pose drawn from seed k; else -1
  bool moved = false;  ///< Motions: the input under the rigid motion drawn from `seed`
  int seed = 1;        ///< sampling (synthetic), noise, scanner placement and the rigid motion
  std::string level;   ///< as printed: "0.5", "3", "rest", "2"
};

struct RunRecord {
  RunSpec spec;
  bool extracted = false;  ///< the skeleton was extracted (TOSCA always; synthetic with --skeleton extract)
  std::size_t points = 0;  ///< points after the scan
  std::size_t samples = 0;
  std::size_t evaluated = 0;
  double rate5 = 0;
  double rate10 = 0;
  double coverage = 0;
  double orbit = 0;
  bool hasParts = false;  ///< the shape has limb labels (synthetic) and the detection regions
  double clusterAri = 0;  ///< adjusted Rand index of the clusters against the limbs' orbits
  double regionAri = 0;   ///< of the regions against the limbs with their side
  int clusters = 0;       ///< orbits (clusters after merging) and regions of the detection
  int regions = 0;
  int spectralClusters = 0;  ///< the spectral analysis's count K
  double distortion = 0;     ///< the map's confidence (core/confidence.h): mean neighbour distortion
  double involution = 0;
  double confidence = 0;  ///< the estimated rate
  bool poor = false;      ///< the map's confidence is below confidence.warn_below (a warning)
  double extractMs = 0;
  double detectMs = 0;
  std::vector<double> curve;  ///< rate against the bounding-box diagonal along the thresholds
  std::string error;          ///< a run the detection or the scoring refused (its rates count as 0)
};

/// A shape before any perturbation: positions with outward normals (for the scanner), its skeleton when the
/// generator gives one, and its true partners.
struct BaseShape {
  core::PointCloud cloud;
  std::vector<std::array<int, 3>> triangles;  ///< TOSCA and FAUST: the mesh's faces
  std::optional<core::Skeleton> skeleton;
  std::vector<std::vector<int>> truth;
  std::vector<int> parts;               ///< synthetic: each point's limb with its side (empty for real shapes)
  core::Vec3 up = core::Vec3::UnitY();  ///< the axis the virtual scanners circle
};

/// What one run detects on and is scored against.
struct RunInput {
  std::vector<core::Vec3> points;
  std::vector<std::array<int, 3>> triangles;  ///< with --faces, a complete real shape's faces (indices of `points`)
  std::vector<core::Vec3> scored;  ///< the points the map is scored on: `points` before the rigid motion (a map of
                                   ///< indices; so every motion of a shape is scored against the same diagonal)
  std::optional<core::Skeleton> skeleton;
  std::vector<std::vector<int>> truth;
  std::vector<int> parts;  ///< per point, as BaseShape::parts
};

/// Shortest decimal text for option values such as 0.2 (not 0.200000).
std::string shortNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

/// More virtual scanners than this cover a shape as a complete scan would (the paper's Fig. 9 uses up to 6).
constexpr int kMaxViews = 64;

/// A whole number in [minimum, maximum] (the maxima keep a sweep's work bounded: docs/cli.md: Limits).
int parseCount(const std::string& text, const std::string& option, int minimum, int maximum = 1000000) {
  std::size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || value < minimum || value > maximum) {
    throw UsageError("--" + option + " expects a whole number from " + std::to_string(minimum) + " to " +
                     std::to_string(maximum) + ", got '" + text + "'");
  }
  return static_cast<int>(value);
}

double parseLevel(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double value = -1;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(value >= 0) || !std::isfinite(value)) {
    throw UsageError("--" + option + " expects comma-separated numbers >= 0, got '" + text + "'");
  }
  return value;
}

std::vector<Experiment> parseExperiments(const std::string& text) {
  std::vector<Experiment> experiments;
  for (const std::string& item : splitList(text)) {
    const auto found =
        std::find_if(kExperiments.begin(), kExperiments.end(), [&](Experiment e) { return experimentName(e) == item; });
    if (found == kExperiments.end()) {
      throw UsageError("--experiments expects a comma-separated list of noise, views, poses, motions; got '" + item +
                       "'");
    }
    if (std::find(experiments.begin(), experiments.end(), *found) == experiments.end()) experiments.push_back(*found);
  }
  if (experiments.empty()) throw UsageError("--experiments names no experiment");
  return experiments;
}

ShapeSpec realShape(const std::string& name, const fs::path& folder, const std::string& source) {
  return {name, source, folder / (name + ".off"), folder / "corres" / (name + ".vts")};
}

/// Every NAME.off in `folder` with its truth corres/NAME.vts, by name; none where the folder is absent.
std::vector<std::string> shapesIn(const fs::path& folder) {
  std::vector<std::string> names;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const fs::path& file = it->path();
    if (file.extension() != ".off" || !fs::exists(folder / "corres" / (file.stem().string() + ".vts"), error)) continue;
    names.push_back(file.stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

/// "all" (the synthetic shapes and those of "tosca" that are in `toscaFolder`), "synthetic", "tosca", "faust", "real"
/// (every TOSCA and FAUST shape with its truth), the synthetic names,
/// or NAME with NAME.off and corres/NAME.vts in the TOSCA or the FAUST folder.
std::vector<ShapeSpec> parseShapes(const std::string& text, const fs::path& toscaFolder, const fs::path& faustFolder) {
  std::vector<std::string> names;
  for (const std::string& item : splitList(text)) {
    std::vector<std::string> expanded = {item};
    if (item == "all") {
      // The synthetic shapes, and the TOSCA four where the test data is (a checkout alone has only the former).
      expanded.assign(kSyntheticShapes.begin(), kSyntheticShapes.end());
      for (const std::string& name : toscaShapes()) {
        if (fs::exists(toscaFolder / (name + ".off"))) expanded.push_back(name);
      }
    } else if (item == "synthetic") {
      expanded.assign(kSyntheticShapes.begin(), kSyntheticShapes.end());
    } else if (item == "tosca") {
      expanded.assign(toscaShapes().begin(), toscaShapes().end());
    } else if (item == "faust" || item == "real") {
      expanded = item == "real" ? shapesIn(toscaFolder) : std::vector<std::string>{};
      const std::vector<std::string> faust = shapesIn(faustFolder);
      expanded.insert(expanded.end(), faust.begin(), faust.end());
      if (expanded.empty()) {
        throw InputError("--shapes " + item + ": no NAME.off with corres/NAME.vts in " +
                         (item == "real" ? toscaFolder.string() + " or " : std::string()) + faustFolder.string() +
                         " (--tosca DIR and --faust DIR name the folders)");
      }
    }
    for (const std::string& name : expanded) {
      if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    }
  }
  if (names.empty()) throw UsageError("--shapes names no shape");
  std::vector<ShapeSpec> shapes;
  for (const std::string& name : names) {
    if (std::find(kSyntheticShapes.begin(), kSyntheticShapes.end(), name) != kSyntheticShapes.end()) {
      shapes.push_back({name, "synthetic", {}, {}});
      continue;
    }
    std::error_code error;
    ShapeSpec shape = realShape(name, toscaFolder, "tosca");
    if (!fs::exists(shape.mesh, error) && fs::exists(faustFolder / (name + ".off"), error)) {
      shape = realShape(name, faustFolder, "faust");
    }
    const bool known = std::find(toscaShapes().begin(), toscaShapes().end(), name) != toscaShapes().end();
    if (!known && !fs::exists(shape.mesh, error)) {
      throw UsageError(
          "--shapes: unknown shape '" + name +
          "' (expected all, synthetic, tosca, faust, real, humanoid, quadruped, or NAME with NAME.off in " +
          toscaFolder.string() + " or " + faustFolder.string() + ")");
    }
    for (const fs::path& file : {shape.mesh, shape.truth}) {
      if (!fs::exists(file, error)) {
        throw InputError(file.string() + ": no such file (the shape '" + name +
                         "'; --tosca DIR and --faust DIR name the folders, --shapes synthetic leaves them out)");
      }
    }
    shapes.push_back(shape);
  }
  return shapes;
}

/// Refuses, before any work, to write into a folder that holds files unless --force, and a missing parent.
void checkOutputFolder(const fs::path& folder, bool force) {
  std::error_code error;
  if (fs::exists(folder, error)) {
    if (!fs::is_directory(folder, error)) {
      throw OutputError("--out " + folder.string() + ": a file of that name exists, expected a folder");
    }
    if (!force && fs::directory_iterator(folder, error) != fs::directory_iterator()) {
      throw OutputError("--out " + folder.string() +
                        ": the folder is not empty; choose a new folder or pass --force to overwrite the sweep's "
                        "files in it");
    }
    // The files the sweep replaces, checked as every command checks its outputs (a FIFO, a device, a folder or
    // a dangling link of that name: exit 2), before hours of runs and not after them.
    const auto checkExisting = [&](const fs::path& path) {
      if (fs::symlink_status(path, error).type() != fs::file_type::not_found) checkOutputPath(path.string(), {}, "out");
    };
    for (const char* name : {"runs.csv", "summary.csv", "sweep.md"}) checkExisting(folder / name);
    const fs::path plots = folder / "plots";
    if (fs::symlink_status(plots, error).type() != fs::file_type::not_found) {
      if (!fs::is_directory(plots, error)) {
        throw UsageError("--out " + folder.string() + ": " + plots.string() + " exists and is not a folder");
      }
      for (const fs::directory_entry& entry : fs::directory_iterator(plots, error)) {
        const std::string extension = entry.path().extension().string();
        if (extension == ".png" || extension == ".svg" || extension == ".csv") checkExisting(entry.path());
      }
    }
    return;
  }
  const fs::path parent = folder.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, error)) {
    throw OutputError("cannot create --out " + folder.string() + ": the folder " + parent.string() + " does not exist");
  }
}

SweepConfig parseConfig(const ParsedOptions& options) {
  SweepConfig config;
  config.outDir = options.value("out");
  config.force = options.has("force");
  config.quiet = options.has("quiet");
  if (options.has("quick")) {
    // Small enough for the tests: one seed, one asymmetric pose besides the rest pose, 3,000 points.
    config.seeds = 1;
    config.poses = 1;
    config.points = 3000;
  }
  if (const auto seeds = options.optionalValue("seeds")) config.seeds = parseCount(*seeds, "seeds", 1, 1000);
  if (const auto poses = options.optionalValue("poses")) config.poses = parseCount(*poses, "poses", 1, 1000);
  if (const auto points = options.optionalValue("points")) config.points = parseCount(*points, "points", 200);
  if (const auto noise = options.optionalValue("noise")) {
    config.noiseLevels.clear();
    for (const std::string& item : splitList(*noise)) config.noiseLevels.push_back(parseLevel(item, "noise"));
    if (config.noiseLevels.empty()) throw UsageError("--noise names no level");
  }
  if (const auto views = options.optionalValue("views")) {
    config.viewCounts.clear();
    for (const std::string& item : splitList(*views))
      config.viewCounts.push_back(parseCount(item, "views", 1, kMaxViews));
    if (config.viewCounts.empty()) throw UsageError("--views names no view count");
  }
  const std::string skeleton = options.valueOr("skeleton", "given");
  if (skeleton != "given" && skeleton != "extract") {
    throw UsageError("--skeleton expects 'given' or 'extract', got '" + skeleton + "'");
  }
  config.extractSynthetic = skeleton == "extract";
  config.faces = options.has("faces");
  if (const auto jitter = options.optionalValue("jitter")) config.jitter = parseLevel(*jitter, "jitter");
  config.experiments = parseExperiments(options.valueOr("experiments", "noise,views,poses"));
  config.params = resolveParams(options);
  config.paramsLabel = "preset " + options.valueOr("preset", "default");
  if (const auto file = options.optionalValue("params")) config.paramsLabel += " + " + *file;
  for (const std::string& assignment : options.values("set")) config.paramsLabel += ", " + assignment;
  config.shapes = parseShapes(options.valueOr("shapes", "all"), options.valueOr("tosca", "../shared/data/tosca_sym"),
                              options.valueOr("faust", "../shared/data/faust_sym"));
  checkOutputFolder(config.outDir, config.force);
  return config;
}

/// The runs in table order: per shape, per experiment, per level, per seed. TOSCA has one pose (no pose runs),
/// and its clean complete input does not depend on the seed (one run).
std::vector<RunSpec> planRuns(const SweepConfig& config) {
  std::vector<RunSpec> runs;
  for (std::size_t s = 0; s < config.shapes.size(); ++s) {
    const bool synthetic = config.shapes[s].synthetic();
    for (const Experiment experiment : config.experiments) {
      const auto add = [&](RunSpec spec, bool seedFree) {
        spec.shape = s;
        spec.experiment = experiment;
        for (int seed = 1; seed <= (seedFree ? 1 : config.seeds); ++seed) {
          spec.seed = seed;
          runs.push_back(spec);
        }
      };
      if (experiment == Experiment::Noise) {
        for (const double noise : config.noiseLevels) {
          RunSpec spec;
          spec.noise = noise;
          spec.level = shortNumber(noise);
          add(spec, !synthetic && noise == 0);
        }
      } else if (experiment == Experiment::Views) {
        for (const int views : config.viewCounts) {
          RunSpec spec;
          spec.views = views;
          spec.level = std::to_string(views);
          add(spec, false);
        }
      } else if (experiment == Experiment::Poses) {
        for (int pose = 0; synthetic && pose <= config.poses; ++pose) {
          RunSpec spec;
          spec.pose = pose;
          spec.level = pose == 0 ? "rest" : std::to_string(pose);
          add(spec, false);
        }
      } else {
        RunSpec spec;
        spec.moved = true;
        spec.level = "rigid";
        add(spec, false);
      }
    }
  }
  return runs;
}

/// A run's seed for one purpose (3: noise, 4: the scanners), decorrelated by splitmix64's finaliser.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ULL + stream;
  x = (x ^ (x >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27U)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31U);
}

BaseShape syntheticBase(const std::string& name, const SweepConfig& config, const RunSpec& spec) {
  core::SyntheticOptions options;
  options.points = config.points;
  options.seed = static_cast<std::uint64_t>(spec.seed);
  if (spec.pose >= 0) {
    options.asymmetricPose = spec.pose > 0;
    options.poseSeed = static_cast<std::uint64_t>(std::max(spec.pose, 1));
  }
  core::SyntheticShape shape = name == "humanoid" ? core::makeHumanoid(options) : core::makeQuadruped(options);
  BaseShape base;
  base.cloud = std::move(shape.cloud);
  base.skeleton = std::move(shape.skeleton);
  base.truth.resize(shape.truePartner.size());
  for (std::size_t i = 0; i < shape.truePartner.size(); ++i) {
    if (shape.truePartner[i] >= 0) base.truth[i] = {shape.truePartner[i]};
  }
  base.parts = std::move(shape.pointPart);
  base.up = core::Vec3::UnitY();
  return base;
}

BaseShape toscaBase(const ShapeSpec& spec) {
  io::TriangleMesh mesh = io::readTriangleMesh(spec.mesh);
  if (mesh.triangles.empty()) throw InputError(spec.mesh.string() + ": expected a triangle mesh, found no faces");
  BaseShape base;
  base.cloud.points = std::move(mesh.vertices.points);
  base.cloud.normals = core::vertexNormals(base.cloud.points, mesh.triangles);
  base.triangles = std::move(mesh.triangles);
  base.truth = io::readSymmetryTruth(spec.truth, base.cloud.size()).partners;
  base.up = core::Vec3::UnitZ();  // the TOSCA shapes stand on z = 0
  return base;
}

/// The rigid motion drawn from `seed`: a rotation uniform over SO(3) (a normalised Gaussian quaternion, Shoemake
/// 1992) about the centroid, then a shift by up to one bounding-box diagonal along each axis.
Eigen::Affine3d rigidMotion(const std::vector<core::Vec3>& points, std::uint64_t seed) {
  std::mt19937_64 rng(mixSeed(seed, 5));
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::Quaterniond rotation(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
  rotation.normalize();
  core::Vec3 centroid = core::Vec3::Zero();
  for (const core::Vec3& p : points) centroid += p;
  centroid /= static_cast<double>(std::max<std::size_t>(points.size(), 1));
  const double diagonal = core::boundingBox(points).diagonal();
  const core::Vec3 shift(uniform(rng) * diagonal, uniform(rng) * diagonal, uniform(rng) * diagonal);
  return Eigen::Affine3d(Eigen::Translation3d(centroid + shift) * rotation * Eigen::Translation3d(-centroid));
}

/// Noise on the positions (σ = spec.noise × the clean mean spacing, normals kept clean as a scanner's surface
/// model would be), then the virtual scan; the truth is restricted to the kept points and renumbered. A run of
/// the motions experiment moves the points, the skeleton and the normals rigidly.
RunInput perturb(const BaseShape& base, const RunSpec& spec, double jitter) {
  if (spec.moved) {
    BaseShape moved = base;
    const Eigen::Affine3d motion = rigidMotion(base.cloud.points, static_cast<std::uint64_t>(spec.seed));
    for (core::Vec3& p : moved.cloud.points) p = motion * p;
    if (jitter > 0) {  // far below the point spacing: results that change with it flip on rounding
      std::mt19937_64 rng(mixSeed(static_cast<std::uint64_t>(spec.seed), 6));
      std::normal_distribution<double> gauss(0.0, jitter * core::principalDiagonal(base.cloud.points));
      for (core::Vec3& p : moved.cloud.points) p += core::Vec3(gauss(rng), gauss(rng), gauss(rng));
    }
    for (core::Vec3& n : moved.cloud.normals) n = motion.linear() * n;
    if (moved.skeleton) {
      for (core::Vec3& node : moved.skeleton->nodes) node = motion * node;
    }
    RunSpec still = spec;
    still.moved = false;
    RunInput input = perturb(moved, still, 0);
    input.scored = base.cloud.points;
    return input;
  }
  RunInput input;
  input.points = base.cloud.points;
  input.skeleton = base.skeleton;
  const double spacing = core::meanSpacing(base.cloud.points);
  const double sigma = spec.noise * spacing;
  if (sigma > 0) {
    std::mt19937_64 rng(mixSeed(static_cast<std::uint64_t>(spec.seed), 3));
    std::normal_distribution<double> gauss(0.0, sigma);
    for (core::Vec3& p : input.points) p += core::Vec3(gauss(rng), gauss(rng), gauss(rng));
  }
  if (spec.views == 0) {
    input.truth = base.truth;
    input.parts = base.parts;
    input.triangles = base.triangles;
    return input;
  }
  core::VirtualScanOptions scan;
  scan.views = spec.views;
  scan.seed = mixSeed(static_cast<std::uint64_t>(spec.seed), 4);
  scan.up = base.up;
  scan.cellSize = spacing;
  scan.noiseSigma = sigma;
  const core::VirtualScanResult seen = core::virtualScan(input.points, base.cloud.normals, scan);
  std::vector<int> newIndex(input.points.size(), -1);
  for (std::size_t k = 0; k < seen.kept.size(); ++k)
    newIndex[static_cast<std::size_t>(seen.kept[k])] = static_cast<int>(k);
  std::vector<core::Vec3> kept;
  kept.reserve(seen.kept.size());
  input.truth.resize(seen.kept.size());
  for (std::size_t k = 0; k < seen.kept.size(); ++k) {
    const auto old = static_cast<std::size_t>(seen.kept[k]);
    kept.push_back(input.points[old]);
    if (!base.parts.empty()) input.parts.push_back(base.parts[old]);
    for (const int partner : base.truth[old]) {
      if (newIndex[static_cast<std::size_t>(partner)] >= 0)
        input.truth[k].push_back(newIndex[static_cast<std::size_t>(partner)]);
    }
  }
  input.points = std::move(kept);
  return input;
}

/// The progress of one run, shown as a share of the whole sweep; Ctrl-C cancels through the line.
class RunProgress : public core::ProgressSink {
 public:
  RunProgress(ProgressLine& line, std::string label, double start, double span)
      : m_line(line), m_label(std::move(label)), m_start(start), m_span(span) {}
  void report(double fraction, std::string_view /*stage*/) override {
    m_line.report(m_start + m_span * std::clamp(fraction, 0.0, 1.0), m_label);
  }
  [[nodiscard]] bool cancelled() const override { return m_line.cancelled(); }

 private:
  ProgressLine& m_line;
  std::string m_label;
  double m_start;
  double m_span;
};

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

/// Detects and scores one run. Returns false if cancelled. Refusals of the detection or the scoring
/// (InputError: e.g. a scan too sparse to extract a skeleton from) are recorded in the run, not thrown.
bool executeRun(const SweepConfig& config, const RunInput& input, const std::string& label, RunRecord& record,
                core::ProgressSink* sink) {
  const ShapeSpec& shape = config.shapes[record.spec.shape];
  record.extracted = !shape.synthetic() || config.extractSynthetic || !input.skeleton;
  record.points = input.points.size();
  try {
    auto inputs = std::make_shared<core::PipelineInputs>();
    inputs->cloud.points = input.points;
    inputs->cloudName = label;
    if (record.extracted) {
      const auto start = std::chrono::steady_clock::now();
      core::PointCloud cloud;
      cloud.points = input.points;
      core::SkeletonChoice choice =
          core::chooseSkeleton(cloud, config.params, sink, 0, config.faces ? &input.triangles : nullptr);
      record.extractMs = millisecondsSince(start);
      if (choice.status == core::Status::Cancelled) return false;
      core::SkeletonExtraction& extraction = choice.extraction;
      inputs->skeleton = std::move(extraction.skeleton);
      inputs->surfaceMap = std::move(extraction.pointToNode);
      inputs->skeletonName = label + " (extracted skeleton)";
    } else {
      inputs->skeleton = *input.skeleton;
      inputs->skeletonName = label + " (the generator's skeleton)";
    }
    const auto start = std::chrono::steady_clock::now();
    const core::DetectionResult result = core::detectSymmetry(*inputs, config.params, sink);
    record.detectMs = millisecondsSince(start);
    if (result.status == core::Status::Cancelled) return false;
    const core::EvaluatedDetection detection = core::evaluatedDetection(result);
    const core::CorrespondenceEvaluation evaluation =
        core::evaluateCorrespondence(input.scored.empty() ? input.points : input.scored, detection, input.truth, {});
    record.samples = evaluation.sampleCount;
    record.evaluated = evaluation.evaluatedCount;
    record.rate5 = evaluation.diagonal.atReport;
    record.rate10 = evaluation.diagonal.atSecond;
    record.coverage = evaluation.coverage;
    record.orbit = evaluation.hasRegions ? evaluation.orbitConsistency : 0.0;
    record.curve = evaluation.diagonal.rate;
    if (result.regions) {
      record.regions = static_cast<int>(result.regions->regions.size());
      record.clusters = result.regions->clusterCount;
      record.spectralClusters = result.stats.spectralClusters;
    }
    if (!input.parts.empty()) {
      const core::PartEvaluation parts = core::evaluateParts(detection, input.parts, input.truth);
      record.hasParts = parts.hasRegions;
      record.clusterAri = parts.clusterAri;
      record.regionAri = parts.regionAri;
    }
    if (result.confidence) {
      record.distortion = result.confidence->distortion;
      record.involution = result.confidence->involution;
      record.confidence = result.confidence->score;
      record.poor = result.confidence->poor;
    }
  } catch (const InputError& error) {
    record.error = oneLine(error.what());
  }
  return true;
}

/// The runs of one table row: a shape, an experiment, a level.
struct Group {
  std::size_t shape = 0;
  Experiment experiment = Experiment::Noise;
  std::string level;
  double x = 0;  ///< the level as a number for the summary plots (poses: 0 = rest)
  std::vector<const RunRecord*> runs;

  [[nodiscard]] std::size_t failed() const {
    return static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), [](auto* r) { return !r->error.empty(); }));
  }
  /// Mean over the runs; a failed run counts as 0.
  template <class Field>
  [[nodiscard]] double mean(Field field) const {
    double sum = 0;
    for (const RunRecord* run : runs) sum += run->error.empty() ? field(*run) : 0.0;
    return runs.empty() ? 0.0 : sum / static_cast<double>(runs.size());
  }
  [[nodiscard]] double minRate5() const {
    double low = 1;
    for (const RunRecord* run : runs) low = std::min(low, run->error.empty() ? run->rate5 : 0.0);
    return low;
  }
  /// Mean time of the runs that finished.
  [[nodiscard]] double meanMs() const {
    double sum = 0;
    std::size_t count = 0;
    for (const RunRecord* run : runs) {
      if (!run->error.empty()) continue;
      sum += run->extractMs + run->detectMs;
      ++count;
    }
    return count == 0 ? 0.0 : sum / static_cast<double>(count);
  }
  [[nodiscard]] std::vector<double> meanCurve(std::size_t length) const {
    std::vector<double> curve(length, 0.0);
    for (const RunRecord* run : runs) {
      for (std::size_t i = 0; i < length && i < run->curve.size(); ++i) curve[i] += run->curve[i];
    }
    for (double& value : curve) value /= static_cast<double>(std::max<std::size_t>(runs.size(), 1));
    return curve;
  }
};

std::vector<Group> groupRuns(const std::vector<RunRecord>& records) {
  std::vector<Group> groups;
  for (const RunRecord& record : records) {
    const RunSpec& spec = record.spec;
    if (groups.empty() || groups.back().shape != spec.shape || groups.back().experiment != spec.experiment ||
        groups.back().level != spec.level) {
      Group group;
      group.shape = spec.shape;
      group.experiment = spec.experiment;
      group.level = spec.level;
      group.x = spec.experiment == Experiment::Noise   ? spec.noise
                : spec.experiment == Experiment::Views ? spec.views
                : spec.experiment == Experiment::Poses ? spec.pose
                                                       : 0;
      groups.push_back(group);
    }
    groups.back().runs.push_back(&record);
  }
  return groups;
}

std::string skeletonLabel(const RunRecord& record) { return record.extracted ? "extracted" : "given"; }

void writeRunsCsv(std::ostream& out, const SweepConfig& config, const std::vector<RunRecord>& records) {
  out << "shape,source,skeleton,experiment,level,seed,points,samples,evaluated,rate_at_5pct,rate_at_10pct,coverage,"
         "orbit_consistency,spectral_clusters,clusters,regions,cluster_ari,region_ari,distortion,involution,confidence,"
         "extract_ms,detect_ms,"
         "time_ms,error\n";
  for (const RunRecord& r : records) {
    const ShapeSpec& shape = config.shapes[r.spec.shape];
    out << shape.name << ',' << shape.source << ',' << skeletonLabel(r) << ',' << experimentName(r.spec.experiment)
        << ',' << r.spec.level << ',' << r.spec.seed << ',' << r.points << ',' << r.samples << ',' << r.evaluated << ','
        << fixed(r.rate5, 4) << ',' << fixed(r.rate10, 4) << ',' << fixed(r.coverage, 4) << ',' << fixed(r.orbit, 4)
        << ',' << r.spectralClusters << ',' << r.clusters << ',' << r.regions << ','
        << (r.hasParts ? fixed(r.clusterAri, 4) : std::string()) << ','
        << (r.hasParts ? fixed(r.regionAri, 4) : std::string()) << ',' << fixed(r.distortion, 4) << ','
        << fixed(r.involution, 4) << ',' << fixed(r.confidence, 4) << ',' << fixed(r.extractMs, 1) << ','
        << fixed(r.detectMs, 1) << ',' << fixed(r.extractMs + r.detectMs, 1) << ',' << csvField(r.error) << '\n';
  }
}

void writeSummaryCsv(std::ostream& out, const SweepConfig& config, const std::vector<Group>& groups) {
  out << "shape,source,skeleton,experiment,level,runs,failed,points,rate_at_5pct,rate_at_5pct_min,rate_at_10pct,"
         "coverage,orbit_consistency,time_ms\n";
  for (const Group& g : groups) {
    const ShapeSpec& shape = config.shapes[g.shape];
    out << shape.name << ',' << shape.source << ',' << skeletonLabel(*g.runs.front()) << ','
        << experimentName(g.experiment) << ',' << g.level << ',' << g.runs.size() << ',' << g.failed() << ','
        << fixed(g.mean([](const RunRecord& r) { return static_cast<double>(r.points); }), 0) << ','
        << fixed(g.mean([](const RunRecord& r) { return r.rate5; }), 4) << ',' << fixed(g.minRate5(), 4) << ','
        << fixed(g.mean([](const RunRecord& r) { return r.rate10; }), 4) << ','
        << fixed(g.mean([](const RunRecord& r) { return r.coverage; }), 4) << ','
        << fixed(g.mean([](const RunRecord& r) { return r.orbit; }), 4) << ',' << fixed(g.meanMs(), 1) << '\n';
  }
}

/// Rate at 5% (mean over the seeds; a failed run counts as 0 and is marked "*").
std::string rateCell(const Group& group) {
  return fixed(group.mean([](const RunRecord& r) { return r.rate5; })) + (group.failed() > 0 ? "*" : "");
}

/// Pearson's correlation of two equally long series (0 where either is constant).
double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<double>(x.size());
  double mx = 0;
  double my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i] / n, my += y[i] / n;
  double sxy = 0;
  double sxx = 0;
  double syy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

/// The motions experiment: a row per shape with the rate at 5% under each rigid motion, their mean, the worst and
/// the spread (best − worst), then the set's mean, median and worst.
void writeMotionTable(std::ostream& out, const SweepConfig& config, const std::vector<Group>& groups) {
  out << "### Accuracy under rigid motions: rate at 5% of the unmoved shape's bounding-box diagonal, each shape "
         "rotated (uniformly over SO(3)) and shifted by the motion drawn from each seed";
  if (config.jitter > 0) out << ", then jittered (Gaussian, σ = " << shortNumber(config.jitter) << " × the diagonal)";
  out << "\n\n";
  out << "| shape | source | skeleton |";
  for (int seed = 1; seed <= config.seeds; ++seed) out << " motion " << seed << " |";
  out << " mean | worst | spread |\n|---|---|---|";
  for (int seed = 1; seed <= config.seeds; ++seed) out << "---|";
  out << "---|---|---|\n";
  std::vector<double> means;
  std::vector<double> worsts;
  double spreadMax = 0;
  for (const Group& g : groups) {
    if (g.experiment != Experiment::Motions) continue;
    const ShapeSpec& shape = config.shapes[g.shape];
    out << "| " << shape.name << " | " << shape.source << " | " << skeletonLabel(*g.runs.front()) << " |";
    double best = 0;
    for (const RunRecord* run : g.runs) {
      const double rate = run->error.empty() ? run->rate5 : 0.0;
      best = std::max(best, rate);
      out << ' ' << fixed(rate) << (run->error.empty() ? "" : "*") << " |";
    }
    const double mean = g.mean([](const RunRecord& r) { return r.rate5; });
    means.push_back(mean);
    worsts.push_back(g.minRate5());
    spreadMax = std::max(spreadMax, best - g.minRate5());
    out << ' ' << fixed(mean) << " | " << fixed(g.minRate5()) << " | " << fixed(best - g.minRate5()) << " |\n";
  }
  if (means.empty()) return;
  std::vector<double> sorted = means;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  const double median = n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
  double total = 0;
  for (const double mean : means) total += mean;
  const auto below = std::count_if(worsts.begin(), worsts.end(), [](double w) { return w < 0.8; });
  out << "\n"
      << n << " shapes: mean " << fixed(total / static_cast<double>(n)) << ", median " << fixed(median) << ", worst "
      << fixed(*std::min_element(worsts.begin(), worsts.end())) << "; " << below
      << " with a motion below 0.80; largest spread " << fixed(spreadMax) << ".";
  std::vector<double> rates;
  std::vector<double> distortions;
  std::vector<double> scores;
  std::size_t warned = 0;
  std::size_t poorUnwarned = 0;
  for (const Group& g : groups) {
    if (g.experiment != Experiment::Motions) continue;
    for (const RunRecord* run : g.runs) {
      if (!run->error.empty()) continue;
      rates.push_back(run->rate5);
      distortions.push_back(run->distortion);
      scores.push_back(run->confidence);
      const bool warning = run->poor;
      warned += warning ? 1 : 0;
      poorUnwarned += !warning && run->rate5 < 0.8 ? 1 : 0;
    }
  }
  if (rates.size() >= 3) {
    out << " The map's confidence (distortion) against the true rate over the " << rates.size() << " runs: correlation "
        << fixed(pearson(distortions, rates)) << " (estimated rate: " << fixed(pearson(scores, rates)) << "); "
        << warned << " runs warned, " << poorUnwarned << " below 0.80 without a warning.";
  }
  out << "\n\n";
}

/// One compact table per experiment: a row per shape, a column per level, rate at 5%.
void writeExperimentTable(std::ostream& out, const SweepConfig& config, const std::vector<Group>& groups,
                          Experiment experiment) {
  std::vector<std::string> levels;
  for (const Group& g : groups) {
    if (g.experiment == experiment && std::find(levels.begin(), levels.end(), g.level) == levels.end()) {
      levels.push_back(g.level);
    }
  }
  if (levels.empty()) return;
  switch (experiment) {
    case Experiment::Noise:
      out << "### Accuracy against noise (paper Fig. 10): rate at 5%, Gaussian σ = level × mean point spacing\n\n";
      out << "| shape | skeleton |";
      for (const std::string& level : levels) out << " σ " << level << " |";
      break;
    case Experiment::Views:
      out << "### Accuracy against missing data (paper Fig. 9): rate at 5%, partial scans from k virtual views\n\n";
      out << "| shape | skeleton |";
      for (const std::string& level : levels) out << ' ' << level << (level == "1" ? " view" : " views") << " |";
      break;
    case Experiment::Poses:
      out << "### Accuracy across poses (paper Fig. 7): rate at 5%, clean complete shapes; synthetic shapes only "
             "(TOSCA has one pose per shape)\n\n";
      out << "| shape | skeleton |";
      for (const std::string& level : levels) out << ' ' << (level == "rest" ? "rest pose" : "pose " + level) << " |";
      break;
    case Experiment::Motions:
      writeMotionTable(out, config, groups);
      return;
  }
  out << "\n|---|---|";
  for (std::size_t i = 0; i < levels.size(); ++i) out << "---|";
  out << '\n';
  for (std::size_t s = 0; s < config.shapes.size(); ++s) {
    std::vector<const Group*> row;
    for (const std::string& level : levels) {
      const auto found = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
        return g.shape == s && g.experiment == experiment && g.level == level;
      });
      row.push_back(found == groups.end() ? nullptr : &*found);
    }
    const auto first = std::find_if(row.begin(), row.end(), [](const Group* g) { return g != nullptr; });
    if (first == row.end()) continue;
    out << "| " << config.shapes[s].name << " | " << skeletonLabel(*(*first)->runs.front()) << " |";
    for (const Group* g : row) out << ' ' << (g ? rateCell(*g) : "–") << " |";
    out << '\n';
  }
  out << '\n';
}

void writeMarkdown(std::ostream& out, const SweepConfig& config, const std::vector<Group>& groups, double wallSeconds) {
  bool anySynthetic = false;
  bool anyTosca = false;
  for (const ShapeSpec& shape : config.shapes) (shape.synthetic() ? anySynthetic : anyTosca) = true;
  out << "## Robustness sweep (`symskel sweep`, " << version() << ", git " << gitRevision() << ")\n\n";
  out << "Parameters: " << config.paramsLabel << ". ";
  if (anySynthetic) {
    out << "Synthetic shapes: " << config.points << " points, "
        << (config.seeds == 1 ? std::string("seed 1") : "seeds 1–" + std::to_string(config.seeds)) << ", skeleton "
        << (config.extractSynthetic ? "extracted from each input (Cao et al. 2010)" : "given (the generator's joints)")
        << ". ";
  }
  if (anyTosca) {
    out << "TOSCA and FAUST shapes: mesh vertices" << (config.faces ? " with the mesh's faces" : "")
        << ", skeleton extracted from each input. ";
  }
  const auto running = [&config](Experiment e) {
    return std::find(config.experiments.begin(), config.experiments.end(), e) != config.experiments.end();
  };
  out << "Rate at 5% (10%): share of the samples with a true partner whose detected partner lies within 5% (10%) of "
         "the input's bounding-box diagonal of the true one (`symskel eval`'s protocol); mean over the seeds, a "
         "failed run (marked *) counting as 0. ";
  if (running(Experiment::Noise)) out << "Noise: Gaussian, σ = level × the mean point spacing. ";
  if (running(Experiment::Views))
    out << "Views: points seen by k virtual depth scanners around the up axis, 20° above the horizon. ";
  if (running(Experiment::Poses))
    out << "TOSCA has one pose per shape: the pose rows cover the synthetic shapes only. ";
  out << "Whole sweep: " << fixed(wallSeconds, 0) << " s.\n\n";
  for (const Experiment experiment : config.experiments) writeExperimentTable(out, config, groups, experiment);
  out << "### All figures\n\n";
  out << "| shape | skeleton | experiment | level | runs | points | rate@5% | min | rate@10% | coverage | orbit "
         "consistency | time (ms) |\n";
  out << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Group& g : groups) {
    out << "| " << config.shapes[g.shape].name << " | " << skeletonLabel(*g.runs.front()) << " | "
        << experimentName(g.experiment) << " | " << g.level << " | " << g.runs.size();
    if (g.failed() > 0) out << " (" << g.failed() << " failed)";
    out << " | " << fixed(g.mean([](const RunRecord& r) { return static_cast<double>(r.points); }), 0) << " | "
        << rateCell(g) << " | " << fixed(g.minRate5()) << " | "
        << fixed(g.mean([](const RunRecord& r) { return r.rate10; })) << " | "
        << fixed(g.mean([](const RunRecord& r) { return r.coverage; })) << " | "
        << fixed(g.mean([](const RunRecord& r) { return r.orbit; })) << " | " << fixed(g.meanMs(), 0) << " |\n";
  }
  std::vector<const RunRecord*> failures;
  for (const Group& g : groups) {
    for (const RunRecord* run : g.runs) {
      if (!run->error.empty()) failures.push_back(run);
    }
  }
  if (!failures.empty()) {
    out << "\nFailed runs:\n\n";
    for (const RunRecord* run : failures) {
      out << "- " << config.shapes[run->spec.shape].name << ' ' << experimentName(run->spec.experiment) << ' '
          << run->spec.level << " seed " << run->spec.seed << ": " << run->error << '\n';
    }
  }
}

std::array<std::uint8_t, 3> seriesColor(std::size_t index) {
  static constexpr std::array<std::array<std::uint8_t, 3>, 10> kPalette = {{{31, 119, 180},
                                                                            {255, 127, 14},
                                                                            {44, 160, 44},
                                                                            {214, 39, 40},
                                                                            {148, 103, 189},
                                                                            {140, 86, 75},
                                                                            {227, 119, 194},
                                                                            {127, 127, 127},
                                                                            {188, 189, 34},
                                                                            {23, 190, 207}}};
  return kPalette[index % kPalette.size()];
}

std::string levelLabel(Experiment experiment, const std::string& level) {
  switch (experiment) {
    case Experiment::Noise:
      return "noise " + level;
    case Experiment::Views:
      return level + (level == "1" ? " view" : " views");
    case Experiment::Poses:
      return level == "rest" ? "rest pose" : "pose " + level;
    case Experiment::Motions:
      return "rigid motion";
  }
  return level;
}

/// The plots: per shape and experiment, the mean correspondence-rate curve of every level; per experiment, the
/// rate at 5% against the level, a series per shape.
std::vector<std::pair<std::string, io::CurvePlot>> makePlots(const SweepConfig& config,
                                                             const std::vector<Group>& groups,
                                                             const std::vector<double>& thresholds) {
  std::vector<std::pair<std::string, io::CurvePlot>> plots;
  for (std::size_t s = 0; s < config.shapes.size(); ++s) {
    for (const Experiment experiment : config.experiments) {
      io::CurvePlot plot;
      plot.xName = "epsilon";
      plot.xLabel = "ε: error / bounding-box diagonal";
      plot.yLabel = "correspondence rate";
      plot.x = thresholds;
      plot.markerX = 0.05;
      plot.markerLabel = "5%";
      for (const Group& g : groups) {
        if (g.shape != s || g.experiment != experiment) continue;
        plot.series.push_back({experimentName(experiment) + "_" + g.level, levelLabel(experiment, g.level),
                               g.meanCurve(thresholds.size()), seriesColor(plot.series.size())});
      }
      if (plot.series.empty()) continue;
      const auto first = std::find_if(groups.begin(), groups.end(),
                                      [&](const Group& g) { return g.shape == s && g.experiment == experiment; });
      plot.title = config.shapes[s].name + ": " + experimentName(experiment) + " (" +
                   skeletonLabel(*first->runs.front()) + " skeleton), mean over seeds";
      plots.emplace_back(config.shapes[s].name + "-" + experimentName(experiment), std::move(plot));
    }
  }
  for (const Experiment experiment : config.experiments) {
    std::vector<double> xs;
    for (const Group& g : groups) {
      if (g.experiment == experiment && std::find(xs.begin(), xs.end(), g.x) == xs.end()) xs.push_back(g.x);
    }
    std::sort(xs.begin(), xs.end());
    if (xs.size() < 2) continue;
    io::CurvePlot plot;
    plot.title = "rate at 5% against " + experimentName(experiment) + ", mean over seeds";
    plot.xName = experiment == Experiment::Noise ? "noise" : experiment == Experiment::Views ? "views" : "pose";
    plot.xLabel = experiment == Experiment::Noise   ? "noise sigma / mean point spacing"
                  : experiment == Experiment::Views ? "virtual views"
                                                    : "pose (0: rest pose)";
    plot.yLabel = "correspondence rate at 5%";
    plot.x = xs;
    for (std::size_t s = 0; s < config.shapes.size(); ++s) {
      std::vector<double> y(xs.size(), 0.0);
      bool complete = true;
      for (std::size_t i = 0; i < xs.size(); ++i) {
        const auto found = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
          return g.shape == s && g.experiment == experiment && g.x == xs[i];
        });
        if (found == groups.end()) {
          complete = false;
          break;
        }
        y[i] = found->mean([](const RunRecord& r) { return r.rate5; });
      }
      if (complete) {
        plot.series.push_back({config.shapes[s].name, config.shapes[s].name, y, seriesColor(plot.series.size())});
      }
    }
    if (!plot.series.empty()) plots.emplace_back(experimentName(experiment), std::move(plot));
  }
  return plots;
}

std::string runLabel(const SweepConfig& config, const RunSpec& spec) {
  return config.shapes[spec.shape].name + " " + levelLabel(spec.experiment, spec.level) + ", seed " +
         std::to_string(spec.seed);
}

int runSweep(const ParsedOptions& options) {
  const SweepConfig config = parseConfig(options);
  const auto sweepStart = std::chrono::steady_clock::now();
  const std::vector<RunSpec> runs = planRuns(config);
  if (runs.empty()) {
    throw UsageError("nothing to run: the pose experiment covers the synthetic shapes only (TOSCA has one pose)");
  }
  std::vector<fs::path> protectedInputs;
  std::map<std::size_t, BaseShape> toscaBases;
  for (std::size_t s = 0; s < config.shapes.size(); ++s) {
    if (config.shapes[s].synthetic()) continue;
    protectedInputs.push_back(config.shapes[s].mesh);
    protectedInputs.push_back(config.shapes[s].truth);
    if (const auto partner = io::partnerVertexList(config.shapes[s].truth)) protectedInputs.push_back(*partner);
    toscaBases.emplace(s, toscaBase(config.shapes[s]));
  }

  const bool interactive = stderrIsTerminal();
  ProgressLine progress(std::cerr, !config.quiet && interactive, interactive);
  std::vector<RunRecord> records;
  records.reserve(runs.size());
  std::vector<double> thresholds;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunSpec& spec = runs[i];
    const std::string label = runLabel(config, spec);
    const std::string counter = "[" + std::to_string(i + 1) + "/" + std::to_string(runs.size()) + "] ";
    RunProgress sink(progress, counter + label, static_cast<double>(i) / static_cast<double>(runs.size()),
                     1.0 / static_cast<double>(runs.size()));
    sink.report(0, "");
    const ShapeSpec& shape = config.shapes[spec.shape];
    const RunInput input = perturb(
        shape.synthetic() ? syntheticBase(shape.name, config, spec) : toscaBases.at(spec.shape), spec, config.jitter);
    RunRecord record;
    record.spec = spec;
    if (!executeRun(config, input, label, record, &sink) || progress.cancelled()) {
      progress.finish();
      std::cerr << "symskel: cancelled; nothing written\n";
      return kExitCancelled;
    }
    if (thresholds.empty() && record.error.empty()) {
      core::EvaluationOptions defaults;
      for (std::size_t k = 0; k < record.curve.size(); ++k) thresholds.push_back(defaults.thresholdStep * k);
    }
    progress.finish();
    if (!config.quiet) {
      std::cerr << "symskel: " << counter << terminalSafe(label) << ": ";
      if (record.error.empty()) {
        std::cerr << "rate@5% " << fixed(record.rate5) << ", coverage " << fixed(record.coverage) << ", "
                  << record.points << " points, " << fixed((record.extractMs + record.detectMs) / 1000, 1) << " s\n";
      } else {
        std::cerr << "failed: " << oneLine(terminalSafe(record.error)) << '\n';
      }
    }
    records.push_back(std::move(record));
  }
  const double wallSeconds = millisecondsSince(sweepStart) / 1000;
  if (progress.release()) {  // Ctrl-C after the last run: honoured; one while writing ends the run (io's handler)
    std::cerr << "symskel: cancelled; nothing written\n";
    return kExitCancelled;
  }

  const std::vector<Group> groups = groupRuns(records);
  std::error_code error;
  fs::create_directory(config.outDir, error);
  if (error && !fs::is_directory(config.outDir)) {
    throw OutputError("cannot create --out " + config.outDir.string() + ": " + error.message());
  }
  const fs::path plotDir = config.outDir / "plots";
  std::ostringstream markdown;
  writeMarkdown(markdown, config, groups, wallSeconds);
  io::OutputGroup outputs;  // the three tables all new or none
  io::writeFileAtomically(
      config.outDir / "runs.csv", [&](std::ostream& out) { writeRunsCsv(out, config, records); }, protectedInputs,
      &outputs);
  io::writeFileAtomically(
      config.outDir / "summary.csv", [&](std::ostream& out) { writeSummaryCsv(out, config, groups); }, protectedInputs,
      &outputs);
  io::writeFileAtomically(
      config.outDir / "sweep.md", [&](std::ostream& out) { out << markdown.str(); }, protectedInputs, &outputs);
  outputs.commit();
  std::size_t plotCount = 0;
  if (thresholds.size() >= 2) {  // at least one run was scored
    fs::create_directory(plotDir, error);
    if (error && !fs::is_directory(plotDir)) {
      throw OutputError("cannot create " + plotDir.string() + ": " + error.message());
    }
    for (const auto& [name, plot] : makePlots(config, groups, thresholds)) {
      io::writeCurvePng(plotDir / (name + ".png"), plot, protectedInputs);
      io::writeCurveSvg(plotDir / (name + ".svg"), plot, protectedInputs);
      io::writeCurveCsv(plotDir / (name + ".csv"), plot, protectedInputs);
      ++plotCount;
    }
  }
  if (!config.quiet) {
    std::cout << terminalSafe(markdown.str() + "\nwrote " + shownName((config.outDir / "runs.csv").string()) + ", " +
                              shownName((config.outDir / "summary.csv").string()) + ", " +
                              shownName((config.outDir / "sweep.md").string()) + " and " + std::to_string(plotCount) +
                              " plots in " + shownName(plotDir.string()) + " (PNG, SVG, CSV); " +
                              std::to_string(records.size()) + " runs in " + fixed(wallSeconds, 0) + " s\n");
  }
  return kExitOk;
}

}  // namespace

Command sweepCommand() {
  Command command;
  command.name = "sweep";
  command.summary = "robustness sweep: accuracy against noise, missing data and pose (paper Figs. 7, 9, 10)";
  command.description =
      "Reproduces the paper's robustness experiments and scores them with `symskel eval`'s protocol:\n"
      "Gaussian noise of 0, 0.2, 0.5 and 1.0 × the mean point spacing (Fig. 10), partial scans from 5, 3, 2\n"
      "and 1 virtual views (Fig. 9) and re-posed shapes (Fig. 7: the symmetric rest pose and seeded asymmetric\n"
      "poses; synthetic shapes only, TOSCA has one pose per shape). Shapes: the seeded synthetic humanoid and\n"
      "quadruped (detected with their own skeleton, or with --skeleton extract an extracted one) and the TOSCA\n"
      "shapes cat0, horse0, david0, michael0 with their ground truth (always with an extracted skeleton);\n"
      "--shapes real takes every TOSCA and FAUST shape with its truth. The motions experiment detects each shape\n"
      "under --seeds random rigid motions and reports per shape the mean, the worst and the spread.\n"
      "Each run detects as `symskel detect` does and records the rate at 5% and 10% of the bounding-box diagonal,\n"
      "coverage, orbit consistency and time. Writes DIR/runs.csv (one row per run), DIR/summary.csv and\n"
      "DIR/sweep.md (mean over seeds per shape, experiment and level) and DIR/plots/ (per shape and experiment\n"
      "the correspondence-rate curves, per experiment the rate at 5% against the level; PNG, SVG and CSV).\n"
      "The Markdown tables also go to stdout, one line per run to stderr.";
  command.options = {
      {"out", "DIR", "the folder to write (created; an existing non-empty one needs --force)", true},
      {"force", "", "write into an existing non-empty --out folder, replacing the sweep's files there"},
      {"shapes", "LIST",
       "humanoid, quadruped, cat0, horse0, david0, michael0, another NAME in --tosca or --faust, synthetic, tosca, "
       "faust (every FAUST shape), real (every TOSCA and FAUST shape with its truth), all (the synthetic shapes and "
       "those of tosca that --tosca holds; default: all)"},
      {"tosca", "DIR",
       "the TOSCA folder: NAME.off and corres/NAME.vts + NAME.sym.vts (default: ../shared/data/tosca_sym)"},
      {"faust", "DIR", "the FAUST folder, laid out as the TOSCA one (default: ../shared/data/faust_sym)"},
      {"experiments", "LIST",
       "comma-separated: noise, views, poses, motions (default: noise, views, poses; motions: each shape under "
       "--seeds rigid motions)"},
      {"noise", "LIST", "noise levels, × the mean point spacing (default: 0,0.2,0.5,1)"},
      {"views", "LIST", "virtual view counts (default: 5,3,2,1)"},
      {"seeds", "N", "seeds 1..N per level: sampling and pose of the synthetic shapes, noise, scanners (default: 3)"},
      {"poses", "N", "asymmetric poses besides the rest pose, synthetic shapes only (default: 4)"},
      {"points", "N", "points of a complete synthetic shape (default: 6000)"},
      {"skeleton", "given|extract", "synthetic shapes: the generator's skeleton or an extracted one (default: given)"},
      {"faces", "", "TOSCA and FAUST: give the extraction the mesh's faces (complete inputs; default: vertices only)"},
      {"jitter", "SIGMA",
       "motions: Gaussian jitter after each motion, SIGMA × the diagonal (e.g. 1e-5: far below any scanner's noise; "
       "default: 0)"},
      {"params", "FILE.json", "parameter file (\"name\": value, optional \"preset\")"},
      {"preset", "default|paper", "base parameters (default: default)"},
      {"set", "NAME=VALUE", "set one parameter, e.g. similarity.threshold=0.05", false, true},
      {"quick", "", "a small configuration (1 seed, 1 pose, 3000 points) for tests; explicit options override it"},
      {"quiet", "", "print neither progress nor tables (errors still go to stderr)"},
  };
  command.run = runSweep;
  return command;
}

}  // namespace symskel::cli
