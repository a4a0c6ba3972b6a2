// `symskel bench` (cli/commands/bench.cpp): a --quick run prints every table with its columns and plausible
// figures (no timing thresholds: speed targets are the benchmark's printed figures), writes CSV and Markdown,
// and rejects bad options with one line.
#include "cli_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace symskel::cli::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  return fields;
}

std::vector<std::map<std::string, std::string>> readCsv(const fs::path& path) {
  const std::vector<std::string> rows = lines(readText(path));
  std::vector<std::map<std::string, std::string>> table;
  if (rows.empty()) return table;
  const std::vector<std::string> header = splitCsv(rows.front());
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string> fields = splitCsv(rows[r]);
    EXPECT_EQ(fields.size(), header.size()) << path << " row " << r;
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < header.size() && c < fields.size(); ++c) row[header[c]] = fields[c];
    table.push_back(std::move(row));
  }
  return table;
}

class BenchQuick : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    s_scratch = new ScratchDir();
    s_run = new RunResult(
        runSymskel({"bench", "--quick", "--cache-cloud", (samplesDir() / "elephant.obj").string(), "--cache-skeleton",
                    (samplesDir() / "elephant.tgf").string(), "--csv", (*s_scratch / "bench.csv").string(),
                    "--markdown", (*s_scratch / "bench.md").string()},
                   *s_scratch));
  }
  static void TearDownTestSuite() {
    delete s_run;
    delete s_scratch;
  }
  static ScratchDir* s_scratch;
  static RunResult* s_run;
};
ScratchDir* BenchQuick::s_scratch = nullptr;
RunResult* BenchQuick::s_run = nullptr;

TEST_F(BenchQuick, PrintsEveryTableWithItsColumns) {
  ASSERT_EQ(s_run->exitCode, 0) << s_run->err;
  const std::string& out = s_run->out;
  for (const char* column : {"preprocess",       "electors_ms", "vote",         "scm",
                             "point_map",        "spectral",    "regions",      "total",
                             "peak_rss_mib",     "growth_mib",  "scm_nonzeros", "sparse_scm",
                             "dense_spectral",   "speedup",     "same_pairs",   "point_map_agree_pct",
                             "sfe_dist_err",     "cluster_ari", "iterations",   "time_s",
                             "recomputed_stages"})
    EXPECT_THAT(out, HasSubstr(column)) << column;
  EXPECT_THAT(out, HasSubstr("Sparse path against the dense reference"));
  EXPECT_THAT(out, HasSubstr("Skeleton extraction"));
  EXPECT_THAT(out, HasSubstr("Stage cache"));
  EXPECT_THAT(out, HasSubstr("load average"));
  EXPECT_THAT(s_run->err, HasSubstr("bench: detect humanoid 300 samples"));
}

TEST_F(BenchQuick, DetectionRowsHaveConsistentFigures) {
  ASSERT_EQ(s_run->exitCode, 0) << s_run->err;
  const auto rows = readCsv(*s_scratch / "bench.csv");
  ASSERT_EQ(rows.size(), 2U);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    EXPECT_EQ(row.at("shape"), "humanoid");
    EXPECT_EQ(row.at("samples"), i == 0 ? "300" : "600");
    double sum = 0;
    for (const char* stage : {"preprocess", "electors_ms", "vote", "scm", "point_map", "spectral", "regions"}) {
      const double value = std::stod(row.at(stage));
      EXPECT_GE(value, 0.0) << stage;
      sum += value;
    }
    const double total = std::stod(row.at("total"));
    EXPECT_GT(total, 0.0);
    EXPECT_NEAR(sum, total, 0.02 * total + 0.05);  // the columns are rounded
    EXPECT_GT(std::stoll(row.at("scm_nonzeros")), 0);
    EXPECT_GT(std::stod(row.at("peak_rss_mib")), 1.0);
    EXPECT_GE(std::stod(row.at("peak_rss_mib")), std::stod(row.at("growth_mib")));
  }
  // More samples, more SCM entries.
  EXPECT_LT(std::stoll(rows[0].at("scm_nonzeros")), std::stoll(rows[1].at("scm_nonzeros")));
}

TEST_F(BenchQuick, DenseReferenceAgreesWithTheSparsePath) {
  ASSERT_EQ(s_run->exitCode, 0) << s_run->err;
  const auto rows = readCsv(*s_scratch / "bench-dense.csv");
  ASSERT_EQ(rows.size(), 1U);
  const auto& row = rows.front();
  EXPECT_EQ(row.at("run"), "measured");
  EXPECT_EQ(row.at("samples"), "300");
  EXPECT_EQ(row.at("same_pairs"), "yes");
  // The symmetric node pairs and the point map come before the dense/sparse choice: they must agree exactly
  // (they once did not, at 96.67%: a data race in the point map, fixed). The spectral stages agree to rounding,
  // so k-means, seeded alike, ends in the same partition.
  EXPECT_GE(std::stod(row.at("point_map_agree_pct")), 99.0);
  EXPECT_LT(std::stod(row.at("sfe_dist_err")), 1e-6);
  EXPECT_GE(std::stod(row.at("cluster_ari")), 0.99);
  EXPECT_GT(std::stod(row.at("speedup")), 0.0);
}

TEST_F(BenchQuick, ExtractionAndCacheTables) {
  ASSERT_EQ(s_run->exitCode, 0) << s_run->err;
  const auto extraction = readCsv(*s_scratch / "bench-extract.csv");
  ASSERT_EQ(extraction.size(), 1U);
  EXPECT_EQ(extraction.front().at("points"), "1500");
  EXPECT_GE(std::stoi(extraction.front().at("nodes")), 10);
  EXPECT_GT(std::stod(extraction.front().at("time_s")), 0.0);

  const auto cache = readCsv(*s_scratch / "bench-cache.csv");
  std::map<std::string, std::string> recomputed;
  for (const auto& row : cache)
    recomputed[row.at("change").substr(0, row.at("change").find(' '))] = row.at("recomputed_stages");
  // A later stage's parameter recomputes fewer stages than an earlier one's; nothing changed, nothing recomputed.
  const auto stages = [&](const std::string& name) { return std::stoi(recomputed.at(name)); };
  EXPECT_EQ(stages("no"), 0);
  EXPECT_GT(stages("first"), stages("similarity.threshold"));
  EXPECT_GT(stages("similarity.threshold"), stages("profile.threshold"));
  EXPECT_GT(stages("profile.threshold"), stages("spectral.t"));
  EXPECT_GE(stages("spectral.t"), 1);

  const std::string markdown = readText(*s_scratch / "bench.md");
  EXPECT_THAT(markdown, HasSubstr("| shape | skeleton | points | samples |"));
  EXPECT_THAT(markdown, HasSubstr("### Stage cache"));
}

// The elephant is a bundled sample: the benchmark needs no test data for it, from any folder.
TEST(Bench, TheElephantComesFromTheBundledSamples) {
  const ScratchDir scratch;
  const fs::path csv = scratch / "detect.csv";
  const RunResult run = runSymskel({"bench", "--run", "detect", "--shapes", "elephant", "--samples", "300", "--data",
                                    (scratch / "nowhere").string(), "--csv", csv.string(), "--quiet"},
                                   scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 1U);
  EXPECT_EQ(rows[0].at("shape"), "elephant");
}

// A size predicted above --time-limit is skipped with its prediction: from the previous size, the SCM stage ∝ K²
// (K = min(M, scm.max_samples), the samples the SCM spans), the spectral stage ∝ max(K², M), the others ∝ M²;
// the memory growth ∝ max(K², M). 300 → 600 samples with the cap at 0 (all: K ratio 2) and 450 (K ratio 1.5).
TEST(Bench, ASkippedSizeIsPredictedFromTheSamplesTheScmSpans) {
  const ScratchDir scratch;
  for (const auto& [cap, span] : {std::pair<std::string, double>{"0", 2.0}, {"450", 1.5}}) {
    SCOPED_TRACE(cap);
    const fs::path csv = scratch / ("detect-" + cap + ".csv");
    const RunResult run =
        runSymskel({"bench", "--run", "detect", "--shapes", "humanoid", "--samples", "300,600", "--time-limit",
                    "0.00001", "--set", "scm.max_samples=" + cap, "--csv", csv.string(), "--quiet"},
                   scratch);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto rows = readCsv(csv);
    ASSERT_EQ(rows.size(), 2U);
    EXPECT_EQ(rows[1].at("samples"), "600");
    ASSERT_THAT(rows[1].at("total"), HasSubstr("(skipped)"));
    ASSERT_THAT(rows[1].at("growth_mib"), HasSubstr("(skipped)"));
    const auto& m = rows[0];
    const auto at = [&](const char* column) { return std::stod(m.at(column)); };
    const double others = at("preprocess") + at("electors_ms") + at("vote") + at("point_map") + at("regions");
    const double expected = at("scm") * span * span + at("spectral") * std::max(span * span, 2.0) + others * 4;
    // The table rounds the prediction to 1 ms and its inputs to 3 digits.
    EXPECT_NEAR(std::stod(rows[1].at("total").substr(1)), expected, 0.6 + 0.01 * expected);
    // The growth is printed in whole MiB, the prediction too.
    const double growth = at("growth_mib") * std::max(span * span, 2.0);
    EXPECT_NEAR(std::stod(rows[1].at("growth_mib").substr(1)), growth, 0.6 + 0.5 * std::max(span * span, 2.0));
  }
}

TEST(Bench, RejectsBadOptionsWithOneLine) {
  const ScratchDir scratch;
  for (const std::vector<std::string>& arguments :
       {std::vector<std::string>{"bench", "--samples", "12x"}, std::vector<std::string>{"bench", "--shapes", "dragon"},
        std::vector<std::string>{"bench", "--run", "everything"}, std::vector<std::string>{"bench", "--repeat", "0"}}) {
    const RunResult run = runSymskel(arguments, scratch);
    EXPECT_EQ(run.exitCode, 2) << arguments[1] << ": " << run.err;
    EXPECT_EQ(lines(run.err).size(), 1U) << run.err;
    EXPECT_THAT(run.err, HasSubstr("--" + arguments[1].substr(2))) << run.err;
  }
}

}  // namespace
}  // namespace symskel::cli::test
