// `symskel sweep`'s parts (sweep.cpp: running; sweep_plan.cpp: the command line and the runs' inputs;
// sweep_report.cpp: tables and plots): the types they share, internal to the command.
#pragma once

#include "command_support.h"

#include "symskel/core/params.h"
#include "symskel/core/types.h"
#include "symskel/io/curve_plot.h"

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace symskel::cli::sweep {

namespace fs = std::filesystem;

enum class Experiment { Noise, Views, Poses, Motions };

constexpr std::array<Experiment, 4> kExperiments = {Experiment::Noise, Experiment::Views, Experiment::Poses,
                                                    Experiment::Motions};

[[nodiscard]] inline std::string experimentName(Experiment experiment) {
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

// sweep_plan.cpp
/// Shortest decimal text for option values such as 0.2 (not 0.200000).
[[nodiscard]] std::string shortNumber(double value);
[[nodiscard]] SweepConfig parseConfig(const ParsedOptions& options);
[[nodiscard]] std::vector<RunSpec> planRuns(const SweepConfig& config);
[[nodiscard]] BaseShape syntheticBase(const std::string& name, const SweepConfig& config, const RunSpec& spec);
[[nodiscard]] BaseShape toscaBase(const ShapeSpec& spec);
[[nodiscard]] RunInput perturb(const BaseShape& base, const RunSpec& spec, double jitter);

// sweep_report.cpp
/// A level as the tables print it ("noise 0.5", "3 views", "pose 2", "rest pose", …).
[[nodiscard]] std::string levelLabel(Experiment experiment, const std::string& level);
[[nodiscard]] std::vector<Group> groupRuns(const std::vector<RunRecord>& records);
void writeRunsCsv(std::ostream& out, const SweepConfig& config, const std::vector<RunRecord>& records);
void writeSummaryCsv(std::ostream& out, const SweepConfig& config, const std::vector<Group>& groups);
void writeMarkdown(std::ostream& out, const SweepConfig& config, const std::vector<Group>& groups, double wallSeconds);
[[nodiscard]] std::vector<std::pair<std::string, io::CurvePlot>> makePlots(const SweepConfig& config,
                                                                           const std::vector<Group>& groups,
                                                                           const std::vector<double>& thresholds);

}  // namespace symskel::cli::sweep
