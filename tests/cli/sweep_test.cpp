// `symskel sweep` (cli/commands/sweep.cpp): a --quick sweep of the synthetic shapes (the tables, their rows and
// figures, the plots), one TOSCA run, the output folder's protection and bad options (exit codes, one line).
#include "cli_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <sys/stat.h>

namespace symskel::cli::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

/// A CSV file as rows of named fields (the header gives the names).
std::vector<std::map<std::string, std::string>> readCsv(const fs::path& path) {
  const std::vector<std::string> rows = lines(readText(path));
  std::vector<std::map<std::string, std::string>> table;
  if (rows.empty()) return table;
  const auto split = [](const std::string& line) {
    std::vector<std::string> fields;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, ',')) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    return fields;
  };
  const std::vector<std::string> header = split(rows.front());
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::vector<std::string> fields = split(rows[r]);
    EXPECT_EQ(fields.size(), header.size()) << path << " row " << r;
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < header.size() && c < fields.size(); ++c) row[header[c]] = fields[c];
    table.push_back(std::move(row));
  }
  return table;
}

/// runs.csv and summary.csv of a --quick sweep of the synthetic shapes with their own skeletons in `out`.
void expectEveryRunAndLevel(const fs::path& out) {
  // --quick: one seed; noise 0, 0.2, 0.5, 1; views 5, 3, 2, 1; the rest pose and one asymmetric pose.
  const std::vector<std::string> levels = {"noise 0", "noise 0.2", "noise 0.5", "noise 1",    "views 5",
                                           "views 3", "views 2",   "views 1",   "poses rest", "poses 1"};
  for (const char* file : {"runs.csv", "summary.csv"}) {
    const auto rows = readCsv(out / file);
    ASSERT_EQ(rows.size(), 2 * levels.size()) << file;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const auto& row = rows[i];
      EXPECT_EQ(row.at("shape"), i < levels.size() ? "humanoid" : "quadruped") << file << " row " << i;
      EXPECT_EQ(row.at("skeleton"), "given");
      EXPECT_EQ(row.at("experiment") + " " + row.at("level"), levels[i % levels.size()]) << file << " row " << i;
      for (const char* rate : {"rate_at_5pct", "rate_at_10pct", "coverage", "orbit_consistency"}) {
        const double value = std::stod(row.at(rate));
        EXPECT_GE(value, 0.0) << file << " row " << i << " " << rate;
        EXPECT_LE(value, 1.0) << file << " row " << i << " " << rate;
      }
      EXPECT_LE(std::stod(row.at("rate_at_5pct")), std::stod(row.at("rate_at_10pct")));
      EXPECT_GT(std::stod(row.at("time_ms")), 0.0);
    }
  }
  const auto runs = readCsv(out / "runs.csv");
  for (const auto& row : runs) EXPECT_EQ(row.at("error"), "") << row.at("shape") << " " << row.at("level");
  // Clean shapes with their own skeletons: measured 0.995 (humanoid) and 0.938 (quadruped) at 3,000 points.
  EXPECT_GE(std::stod(runs[0].at("rate_at_5pct")), 0.95) << "humanoid, clean";
  EXPECT_GE(std::stod(runs[levels.size()].at("rate_at_5pct")), 0.9) << "quadruped, clean";
  // A partial scan keeps fewer points than the complete shape.
  EXPECT_LT(std::stoi(runs[7].at("points")), std::stoi(runs[0].at("points"))) << "one view";
  EXPECT_EQ(runs[0].at("points"), "3000");
}

/// sweep.md and the plots of the same sweep; `run` is its process.
void expectTablesAndPlots(const fs::path& out, const RunResult& run) {
  const std::string markdown = readText(out / "sweep.md");
  EXPECT_THAT(markdown, HasSubstr("Accuracy against noise"));
  EXPECT_THAT(markdown, HasSubstr("| shape | skeleton | σ 0 | σ 0.2 | σ 0.5 | σ 1 |"));
  EXPECT_THAT(markdown, HasSubstr("| shape | skeleton | 5 views | 3 views | 2 views | 1 view |"));
  EXPECT_THAT(markdown, HasSubstr("| shape | skeleton | rest pose | pose 1 |"));
  EXPECT_THAT(markdown, HasSubstr("TOSCA has one pose per shape"));
  EXPECT_THAT(markdown, HasSubstr("| humanoid | given | noise | 0 | 1 | 3000 |"));
  EXPECT_THAT(run.out, HasSubstr("Accuracy against missing data")) << "the tables go to stdout too";
  EXPECT_THAT(run.err, HasSubstr("[20/20] quadruped pose 1, seed 1: rate@5% ")) << "one line per run";
  for (const char* name : {"noise", "views", "poses", "humanoid-noise", "quadruped-views", "quadruped-poses"}) {
    for (const char* extension : {".png", ".svg", ".csv"}) {
      const fs::path path = out / "plots" / (std::string(name) + extension);
      ASSERT_TRUE(fs::exists(path)) << path;
      if (std::string(extension) == ".csv") {
        EXPECT_GE(lines(readText(path)).size(), 3U) << path << ": a header and at least two rows";
      } else {
        EXPECT_GT(fs::file_size(path), 1000U) << path;
      }
    }
  }
  EXPECT_EQ(readText(out / "plots" / "noise.png").substr(1, 3), "PNG");
  EXPECT_THAT(readText(out / "plots" / "humanoid-noise.svg"), HasSubstr("<svg"));
}

// One process for both checks: ctest runs each test in its own process, and the sweep takes about 15 s.
TEST(CliSweep, QuickSweepOfTheSyntheticShapes) {
  const ScratchDir scratch;
  const fs::path out = scratch / "sweep";
  const RunResult run = runSymskel({"sweep", "--out", out.string(), "--quick", "--shapes", "synthetic"}, scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  expectEveryRunAndLevel(out);
  expectTablesAndPlots(out, run);
}

// Without the test data (a checkout alone) the default shapes are the synthetic ones, not an error.
TEST(CliSweepOptions, AllIsTheSyntheticShapesWhereTheToscaFolderIsMissing) {
  const ScratchDir scratch;
  const fs::path out = scratch / "sweep";
  const RunResult run = runSymskel({"sweep", "--out", out.string(), "--quick", "--experiments", "poses", "--tosca",
                                    (scratch / "nowhere").string(), "--quiet"},
                                   scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  std::set<std::string> shapes;
  for (const auto& row : readCsv(out / "runs.csv")) shapes.insert(row.at("shape"));
  EXPECT_EQ(shapes, (std::set<std::string>{"humanoid", "quadruped"}));
}

TEST(CliSweepOptions, RefusesANonEmptyFolderUnlessForced) {
  const ScratchDir scratch;
  const fs::path folder = scratch / "taken";
  fs::create_directory(folder);
  writeText(folder / "notes.txt", "keep me\n");
  const std::vector<std::string> small = {"--quick", "--shapes", "humanoid", "--experiments", "poses", "--quiet"};
  std::vector<std::string> arguments = {"sweep", "--out", folder.string()};
  arguments.insert(arguments.end(), small.begin(), small.end());
  expectOneLineError(runSymskel(arguments, scratch), 1, "not empty");
  EXPECT_FALSE(fs::exists(folder / "runs.csv"));
  arguments.push_back("--force");
  const RunResult forced = runSymskel(arguments, scratch);
  ASSERT_EQ(forced.exitCode, 0) << forced.err;
  EXPECT_EQ(readCsv(folder / "runs.csv").size(), 2U) << "the rest pose and pose 1";
  EXPECT_EQ(readText(folder / "notes.txt"), "keep me\n");
  EXPECT_TRUE(forced.out.empty()) << "--quiet";
}

// The sweep's own files in a forced folder are checked as every output is, before the runs: a FIFO or a dangling
// link of that name used to fail with exit 1 after the work, one table already replaced.
TEST(CliSweepOptions, OutputsThatAreNotRegularFilesAreRefusedBeforeTheRuns) {
  const ScratchDir scratch;
  const fs::path folder = scratch / "taken";
  fs::create_directories(folder / "plots");
  writeText(folder / "summary.csv", "old\n");
  ASSERT_EQ(::mkfifo((folder / "runs.csv").c_str(), 0600), 0);
  const std::vector<std::string> arguments = {"sweep",    "--out",         folder.string(), "--quick", "--shapes",
                                              "humanoid", "--experiments", "poses",         "--force", "--quiet"};
  const RunResult fifo = runSymskel(arguments, scratch);
  expectOneLineError(fifo, 2, "runs.csv: is a FIFO (named pipe), expected a regular file");
  EXPECT_EQ(readText(folder / "summary.csv"), "old\n");
  fs::remove(folder / "runs.csv");
  fs::create_symlink(scratch / "nowhere" / "x.png", folder / "plots" / "rate.png");
  expectOneLineError(runSymskel(arguments, scratch), 2, "rate.png: is a symbolic link to");
  EXPECT_EQ(readText(folder / "summary.csv"), "old\n");
}

TEST(CliSweepOptions, BadOptionsGiveExitTwoAndOneLine) {
  const ScratchDir scratch;
  const std::string out = (scratch / "out").string();
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"sweep"}, "--out"},
      {{"sweep", "--out", out, "--experiments", "noise,blur"}, "blur"},
      {{"sweep", "--out", out, "--shapes", "dragon"}, "dragon"},
      {{"sweep", "--out", out, "--seeds", "0"}, "--seeds"},
      {{"sweep", "--out", out, "--points", "lots"}, "--points"},
      {{"sweep", "--out", out, "--noise", "0,-1"}, "--noise"},
      {{"sweep", "--out", out, "--views", "3,0"}, "--views"},
      {{"sweep", "--out", out, "--skeleton", "guess"}, "--skeleton"},
      {{"sweep", "--out", out, "--set", "no.such.parameter=1"}, "no.such.parameter"},
      {{"sweep", "--out", out, "--shapes", "humanoid", "--bogus"}, "--bogus"},
  };
  for (const auto& [arguments, mention] : cases) {
    SCOPED_TRACE(arguments.back());
    expectOneLineError(runSymskel(arguments, scratch), 2, mention);
  }
  EXPECT_FALSE(fs::exists(scratch / "out")) << "nothing is written before the options are checked";
}

TEST(CliSweepOptions, MissingToscaDataIsAnInputError) {
  const ScratchDir scratch;
  expectOneLineError(runSymskel({"sweep", "--out", (scratch / "out").string(), "--shapes", "cat0", "--tosca",
                                 (scratch / "nowhere").string()},
                                scratch),
                     3, "cat0.off");
}

TEST(CliSweepOptions, ToscaRunsWithAnExtractedSkeleton) {
  const fs::path tosca = sharedData() / "tosca_sym";
  if (!fs::exists(tosca / "cat0.off")) GTEST_SKIP() << "no shared data at " << tosca;
  const ScratchDir scratch;
  const fs::path out = scratch / "out";
  const RunResult run = runSymskel({"sweep", "--out", out.string(), "--shapes", "cat0", "--tosca", tosca.string(),
                                    "--experiments", "noise,poses", "--noise", "0", "--seeds", "2", "--quiet"},
                                   scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto rows = readCsv(out / "runs.csv");
  ASSERT_EQ(rows.size(), 1U) << "a clean TOSCA shape does not depend on the seed; no pose rows";
  EXPECT_EQ(rows[0].at("skeleton"), "extracted");
  EXPECT_EQ(rows[0].at("points"), "5000");
  // Measured 0.829 with the extraction of this commit; the aim of issue 5 is 0.8.
  EXPECT_GE(std::stod(rows[0].at("rate_at_5pct")), 0.6);
  EXPECT_GT(std::stod(rows[0].at("extract_ms")), 0.0);
}

// One-view and three-view scans of TOSCA shapes are open surfaces: above them the distance to the cloud grows
// without bound, and the junction repair's ascent once ran away there (horse0 one view seed 2 and michael0 three
// views seed 3 stalled for minutes). They finish now, with a skeleton (no failed run).
TEST(CliSweepOptions, OpenToscaScansFinish) {
  const fs::path tosca = sharedData() / "tosca_sym";
  if (!fs::exists(tosca / "horse0.off") || !fs::exists(tosca / "michael0.off")) GTEST_SKIP() << "no " << tosca;
  for (const auto& [shape, views, seeds] : {std::tuple{"horse0", "1", "2"}, std::tuple{"michael0", "3", "3"}}) {
    const ScratchDir scratch;
    const fs::path out = scratch / "out";
    const RunResult run = runSymskel({"sweep", "--out", out.string(), "--shapes", shape, "--tosca", tosca.string(),
                                      "--experiments", "views", "--views", views, "--seeds", seeds, "--quiet"},
                                     scratch);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto rows = readCsv(out / "runs.csv");
    ASSERT_EQ(rows.size(), static_cast<std::size_t>(std::stoi(seeds))) << shape;
    for (const auto& row : rows) EXPECT_EQ(row.at("error"), "") << shape << " seed " << row.at("seed");
  }
}

// The real benchmark's protocol (issue 21): a shape of each source under three rigid motions, with the per-shape
// table (each motion, mean, worst, spread), the set's mean, median and worst, and the confidence against the rate.
// The skeleton is extracted in the cloud's principal frame, so a rigid motion leaves the result as it is.
TEST(CliSweepOptions, RealShapesUnderRigidMotions) {
  const fs::path tosca = sharedData() / "tosca_sym";
  const fs::path faust = sharedData() / "faust_sym";
  if (!fs::exists(tosca / "cat0.off") || !fs::exists(faust / "tr_reg_001.off")) GTEST_SKIP() << "no shared data";
  const ScratchDir scratch;
  const fs::path out = scratch / "out";
  const RunResult run =
      runSymskel({"sweep", "--out", out.string(), "--shapes", "cat0,tr_reg_001", "--tosca", tosca.string(), "--faust",
                  faust.string(), "--experiments", "motions", "--seeds", "3"},
                 scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const auto rows = readCsv(out / "runs.csv");
  ASSERT_EQ(rows.size(), 6U);
  std::map<std::string, std::vector<double>> rates;
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("experiment"), "motions");
    EXPECT_EQ(row.at("error"), "");
    EXPECT_EQ(row.at("source"), row.at("shape") == "cat0" ? "tosca" : "faust");
    rates[row.at("shape")].push_back(std::stod(row.at("rate_at_5pct")));
    const double confidence = std::stod(row.at("confidence"));
    EXPECT_GE(confidence, 0.0);
    EXPECT_LE(confidence, 1.0);
    EXPECT_GT(std::stod(row.at("distortion")), 0.0);
  }
  for (const auto& [shape, values] : rates) {
    ASSERT_EQ(values.size(), 3U);
    // Measured 2026-12-24: cat0 0.895 and tr_reg_001 1.000 under every motion.
    for (const double rate : values) EXPECT_NEAR(rate, values.front(), 0.05) << shape;
    EXPECT_GE(values.front(), 0.8) << shape;
  }
  EXPECT_THAT(run.out, HasSubstr("| cat0 | tosca | extracted |"));
  EXPECT_THAT(run.out, HasSubstr("| tr_reg_001 | faust | extracted |"));
  EXPECT_THAT(run.out, HasSubstr("2 shapes: mean "));
  EXPECT_THAT(run.out, HasSubstr("correlation"));
}

TEST(CliSweepOptions, TheRealSetNeedsItsFolders) {
  const ScratchDir scratch;
  expectOneLineError(runSymskel({"sweep", "--out", (scratch / "out").string(), "--shapes", "real", "--tosca",
                                 (scratch / "nowhere").string(), "--faust", (scratch / "nowhere").string()},
                                scratch),
                     3, "nowhere");
}

}  // namespace
}  // namespace symskel::cli::test
