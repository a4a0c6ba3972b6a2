// The command table, help, version and usage errors of cli/main.cpp.
#include "cli_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace symskel::cli::test {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::StartsWith;

TEST(CliMain, VersionPrintsTheVersionTheRevisionAndThePaper) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({"--version"}, scratch);
  EXPECT_EQ(run.exitCode, 0);
  // CMake's project VERSION, then the short hash of the commit built (or "unknown" outside git).
  EXPECT_THAT(run.out, MatchesRegex("symskel " SYMSKEL_PROJECT_VERSION " \\(git ([0-9a-f]{7,}(-dirty)?|unknown)\\)\n"
                                    "Implements .*Jiang.*Skeleton-based intrinsic symmetry detection on point "
                                    "clouds.*Graphical Models 75\\(4\\), 2013\\.\n"));
  EXPECT_TRUE(run.err.empty()) << run.err;
  // `symskel version` is the same command.
  const RunResult command = runSymskel({"version"}, scratch);
  EXPECT_EQ(command.exitCode, 0);
  EXPECT_EQ(command.out, run.out);
}

TEST(CliMain, HelpListsEveryCommand) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({"--help"}, scratch);
  EXPECT_EQ(run.exitCode, 0);
  EXPECT_THAT(run.out, HasSubstr("detect"));
  EXPECT_THAT(run.out, HasSubstr("params"));
  EXPECT_THAT(run.out, HasSubstr("Exit codes"));
}

TEST(CliMain, CommandHelpListsItsOptionsWithoutRequiringThem) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({"detect", "--help"}, scratch);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  for (const char* option : {"--cloud", "--skeleton", "--map", "--params", "--preset", "--set", "--largest-component",
                             "--mesh-mode", "--out", "--labels", "--quiet"}) {
    EXPECT_THAT(run.out, HasSubstr(option));
  }
}

TEST(CliMain, NoArgumentsIsAUsageError) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({}, scratch);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_THAT(run.err, HasSubstr("Usage"));
}

TEST(CliMain, UnknownCommandIsAUsageError) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({"frobnicate"}, scratch);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_THAT(run.err, StartsWith("symskel: error: unknown command 'frobnicate'"));
}

TEST(CliMain, UnknownOptionIsAUsageError) {
  const ScratchDir scratch;
  const RunResult run =
      runSymskel({"detect", "--cloud", "a.ply", "--skeleton", "a.cg", "--out", "r.json", "--frob"}, scratch);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_THAT(run.err, StartsWith("symskel: error: unknown option '--frob'"));
}

TEST(CliMain, MissingRequiredOptionIsAUsageError) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({"detect", "--cloud", "a.ply", "--skeleton", "a.cg"}, scratch);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_THAT(run.err, HasSubstr("--out"));
}

TEST(CliMain, OptionWithoutItsValueIsAUsageError) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({"detect", "--cloud"}, scratch);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_THAT(run.err, HasSubstr("--cloud needs a value"));
}

TEST(CliMain, PositionalArgumentIsAUsageError) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({"params", "extra"}, scratch);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_THAT(run.err, HasSubstr("unexpected argument 'extra'"));
}

}  // namespace
}  // namespace symskel::cli::test
