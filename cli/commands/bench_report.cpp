// `symskel bench`: its tables, printed aligned, as CSV and as Markdown.
#include "bench_runs.h"
#include "report_text.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace symskel::cli::bench {

/// A figure of a table, "-" for one not measured (negative).
std::string figure(double value, int digits) { return value < 0 ? "-" : fixed(value, digits); }

std::string scientific(double value) {
  if (value < 0) return "-";
  std::ostringstream out;
  out << std::scientific << std::setprecision(1) << value;
  return out.str();
}

std::string ms(double value) { return figure(value, value < 10 ? 2 : value < 1000 ? 1 : 0); }

void printTable(std::ostream& out, const Table& table) {
  std::vector<std::size_t> width(table.header.size(), 0);
  const auto measure = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < row.size() && c < width.size(); ++c) width[c] = std::max(width[c], row[c].size());
  };
  measure(table.header);
  for (const auto& row : table.rows) measure(row);
  out << table.title << '\n';
  const auto line = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c > 0) out << "  ";
      // Text columns (the first two) left-aligned, figures right-aligned.
      if (c < 2)
        out << std::left << std::setw(static_cast<int>(width[c])) << row[c];
      else
        out << std::right << std::setw(static_cast<int>(width[c])) << row[c];
    }
    out << std::left << '\n';
  };
  line(table.header);
  for (const auto& row : table.rows) line(row);
  for (const std::string& note : table.notes) out << "  " << note << '\n';
  out << '\n';
}

void writeCsv(std::ostream& out, const Table& table) {
  const auto line = [&](const std::vector<std::string>& row) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c > 0 ? "," : "") << csvField(row[c]);
    out << '\n';
  };
  line(table.header);
  for (const auto& row : table.rows) line(row);
}

void writeMarkdown(std::ostream& out, const Table& table) {
  out << "### " << table.title << "\n\n";
  const auto line = [&](const std::vector<std::string>& row) {
    out << '|';
    for (const std::string& cell : row) out << ' ' << cell << " |";
    out << '\n';
  };
  line(table.header);
  out << '|';
  for (std::size_t c = 0; c < table.header.size(); ++c) out << (c < 2 ? "---|" : "---:|");
  out << '\n';
  for (const auto& row : table.rows) line(row);
  out << '\n';
  for (const std::string& note : table.notes) out << note << "\n\n";
}

Table detectTable(const std::vector<DetectRun>& runs) {
  Table table;
  table.title = "Detection: time per stage (ms), memory and SCM size against samples";
  table.header = {"shape",      "skeleton",    "points",       "samples",    "nodes",        "electors",
                  "preprocess", "electors_ms", "vote",         "scm",        "point_map",    "spectral",
                  "regions",    "total",       "peak_rss_mib", "growth_mib", "scm_nonzeros", "clusters"};
  for (const DetectRun& run : runs) {
    if (run.predictedMiB >= 0) {
      std::vector<std::string> row = {run.shape, run.skeletonSource, "-", std::to_string(run.requestedSamples)};
      row.resize(table.header.size(), "-");
      const auto predicted = [](double value) {
        return std::string(1, '~').append(figure(value, 0)).append(" (skipped)");
      };
      row[13] = predicted(run.predictedSeconds * 1000);
      row[15] = predicted(run.predictedMiB);
      table.rows.push_back(std::move(row));
      continue;
    }
    const core::DetectionStats& s = run.last.stats;
    const core::StageTimings& t = run.timings;
    table.rows.push_back({run.shape, run.skeletonSource, std::to_string(run.points), std::to_string(s.samples),
                          std::to_string(s.nodes), std::to_string(s.afterSupport), ms(t.preprocess), ms(t.electors),
                          ms(t.vote), ms(t.scm), ms(t.pointMap), ms(t.spectral), ms(t.regions), ms(t.total),
                          figure(run.peakMiB, 0), figure(run.growthMiB, 0), std::to_string(s.scmNonZeros),
                          std::to_string(s.clusterCount)});
  }
  table.notes = {
      "preprocess: skeleton refinement, geodesics, farthest point sampling, surface map, node features; "
      "peak_rss_mib: the process's peak resident memory during the run; growth_mib: that peak minus the "
      "resident memory before it (the run's own memory; the inputs are allocated before); skipped: the time or "
      "the memory growth predicted from the previous size (time: SCM and spectral ∝ K², K = min(M, "
      "scm.max_samples), the other stages ∝ M²; memory ∝ max(K², M)) is above --time-limit or --memory-limit"};
  return table;
}

Table denseTable(const std::vector<DenseComparison>& comparisons) {
  Table table;
  table.title = "Sparse path against the dense reference (dense SCM + dense symmetric eigensolver)";
  table.header = {
      "shape",          "run",          "samples",      "sparse_scm",  "dense_scm",     "sparse_spectral",
      "dense_spectral", "sparse_total", "dense_total",  "speedup",     "same_pairs",    "point_map_agree_pct",
      "sfe_dist_err",   "cluster_ari",  "clusters_s/d", "regions_s/d", "dense_peak_mib"};
  for (const DenseComparison& c : comparisons) {
    const bool measured = !c.estimated;
    table.rows.push_back(
        {c.shape, measured ? "measured" : "estimated", std::to_string(c.samples), ms(c.sparse.timings.scm),
         ms(c.dense.scm), ms(c.sparse.timings.spectral), ms(c.dense.spectral), ms(c.sparse.timings.total),
         ms(c.dense.total), figure(c.dense.total / std::max(1e-9, c.sparse.timings.total), 1),
         measured ? (c.samePairs ? "yes" : "NO") : "-", measured ? figure(100 * c.pointMapAgreement, 2) : "-",
         measured ? scientific(c.embeddingError) : "-", measured ? figure(c.clusterAgreement, 3) : "-",
         measured ? std::to_string(c.sparseClusters) + "/" + std::to_string(c.denseClusters) : "-",
         measured ? std::to_string(c.sparseRegions) + "/" + std::to_string(c.denseRegions) : "-",
         figure(c.densePeakMiB, 0)});
  }
  table.notes = {
      "times in ms; speedup = dense_total / sparse_total; point_map_agree_pct: % of samples whose "
      "counterpart is the same point; sfe_dist_err: largest difference of the two embeddings' sample-to-sample "
      "distances, relative to the largest (0: isometric); cluster_ari: adjusted Rand index of the cluster labels "
      "(1 = the same partition; k-means can end in another of nearly tied optima on isometric embeddings); estimated: "
      "not run, the dense SCM scaled by M² and the dense spectral stage by M³ from "
      "the measured run above it (the run would exceed --dense-limit)"};
  return table;
}

Table extractTable(const std::vector<ExtractRun>& runs) {
  Table table;
  table.title = "Skeleton extraction (Cao et al. 2010) of the seeded synthetic quadruped";
  table.header = {"shape", "skeleton", "points", "nodes", "iterations", "time_s", "peak_rss_mib", "growth_mib"};
  for (const ExtractRun& run : runs) {
    table.rows.push_back({"quadruped", "extracted", std::to_string(run.points), std::to_string(run.nodes),
                          std::to_string(run.iterations), figure(run.seconds, 2), figure(run.peakMiB, 0),
                          figure(run.growthMiB, 0)});
  }
  return table;
}

Table cacheTable(const std::vector<CacheRun>& runs, const BenchConfig& config) {
  Table table;
  table.title = "Stage cache: time from a parameter change to updated results (" + config.cacheCloud.string() + ")";
  table.header = {"change", "", "time_ms", "recomputed_stages"};
  table.notes = {
      "recomputed_stages: how many of the pipeline's cached stages the run computed; the others came "
      "from the cache"};
  for (const CacheRun& run : runs) table.rows.push_back({run.change, "", ms(run.ms), std::to_string(run.recomputed)});
  return table;
}

}  // namespace symskel::cli::bench
