// `symskel sweep`: the runs' tables (runs.csv, summary.csv, sweep.md) and plots.
#include "report_text.h"
#include "sweep_runs.h"

#include "symskel/io/curve_plot.h"
#include "symskel/version.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace symskel::cli::sweep {
namespace {

std::string skeletonLabel(const RunRecord& record) { return record.extracted ? "extracted" : "given"; }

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

}  // namespace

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

}  // namespace symskel::cli::sweep
