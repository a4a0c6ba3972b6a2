// `symskel sweep`: the command line, the shapes and the runs' inputs (noise, virtual scans, poses, rigid motions).
#include "command_support.h"
#include "report_text.h"
#include "sweep_runs.h"

#include "symskel/core/error.h"
#include "symskel/core/virtual_scan.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/symmetry_truth.h"
#include "symskel/testing/synthetic_shapes.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace symskel::cli::sweep {
namespace {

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
      throw UsageError("--out " + folder.string() + ": a file of that name exists, expected a folder");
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

/// A run's seed for one purpose (3: noise, 4: the scanners), decorrelated by splitmix64's finaliser.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ULL + stream;
  x = (x ^ (x >> 30U)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27U)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31U);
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

}  // namespace

/// Shortest decimal text for option values such as 0.2 (not 0.200000).
std::string shortNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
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

BaseShape syntheticBase(const std::string& name, const SweepConfig& config, const RunSpec& spec) {
  testing::SyntheticOptions options;
  options.points = config.points;
  options.seed = static_cast<std::uint64_t>(spec.seed);
  if (spec.pose >= 0) {
    options.asymmetricPose = spec.pose > 0;
    options.poseSeed = static_cast<std::uint64_t>(std::max(spec.pose, 1));
  }
  testing::SyntheticShape shape = name == "humanoid" ? testing::makeHumanoid(options) : testing::makeQuadruped(options);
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

}  // namespace symskel::cli::sweep
