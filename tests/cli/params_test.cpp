// `symskel params` (cli/commands/params.cpp).
#include "cli_runner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace symskel::cli::test {
namespace {

using ::testing::HasSubstr;

TEST(CliParams, PrintsValidJsonNamingEveryParameter) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({"params"}, scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json table = nlohmann::json::parse(run.out, nullptr, false);
  ASSERT_FALSE(table.is_discarded()) << run.out;
  EXPECT_THAT(run.out, HasSubstr("\"similarity.threshold\""));
}

TEST(CliParams, PaperPresetIsAccepted) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({"params", "--preset", "paper"}, scratch);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_FALSE(nlohmann::json::parse(run.out, nullptr, false).is_discarded());
}

TEST(CliParams, UnknownPresetIsAUsageError) {
  const ScratchDir scratch;
  const RunResult run = runSymskel({"params", "--preset", "fastest"}, scratch);
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_THAT(run.err, HasSubstr("symskel: error: "));
  EXPECT_TRUE(run.out.empty());
}

}  // namespace
}  // namespace symskel::cli::test
