#include "symskel/io/result_io.h"

#include "io_test_support.h"
#include "symskel/core/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace symskel::io {
namespace {

using ::testing::HasSubstr;
using testing::inputErrorOf;
using testing::readText;
using testing::TempDir;

/// A small result made by hand: 3 refined nodes, 4 samples (input points 10, 20, 30, 40), one pair cluster
/// split in two regions and one self-symmetric region.
core::DetectionResult handMadeResult() {
  core::DetectionResult result;
  result.params.similarity.threshold = 0.07;
  auto skeleton = std::make_shared<core::SkeletonStage>();
  skeleton->refined.skeleton.nodes = {{0, 0, 0}, {1, 0.5, 0}, {-1, 0.5, 1.0 / 3.0}};
  skeleton->refined.skeleton.edges = {{0, 1}, {0, 2}};
  result.skeleton = skeleton;
  auto sampling = std::make_shared<core::SamplingStage>();
  sampling->samples = {10, 20, 30, 40};
  sampling->sampleNode = {1, 2, 0, 0};
  result.sampling = sampling;
  auto votes = std::make_shared<core::VoteResult>();
  votes->symmetricPairs = {{{1, 2}, 5.5}};
  votes->axisNodes = {0};
  result.votes = votes;
  auto spectral = std::make_shared<core::SpectralResult>();
  spectral->labels = {0, 2, 1, -1};  // clusters 0 and 2 merged into one orbit
  spectral->eigenvalues = {1.0, 0.25};
  spectral->countScores = {0.5, 0.9};
  spectral->affinityEigenvalues = {1.0, 0.75};
  result.spectral = spectral;
  auto regions = std::make_shared<core::RegionResult>();
  regions->regions = {{.id = 0, .kind = core::RegionKind::Pair, .partner = 1, .cluster = 0, .samples = {0}},
                      {.id = 1, .kind = core::RegionKind::Pair, .partner = 0, .cluster = 0, .samples = {1}},
                      {.id = 2, .kind = core::RegionKind::Self, .partner = -1, .cluster = 1, .samples = {2}}};
  regions->regionOfSample = {0, 1, 2, -1};
  regions->clusterOfSample = {0, 0, 1, -1};
  regions->clusterCount = 2;
  result.regions = regions;
  auto pointMap = std::make_shared<core::PointMapResult>();
  pointMap->partnerPoint = {20, 10, -1, 30};
  result.pointMap = pointMap;
  result.stats.nodes = 3;
  result.stats.scmCoveredSamples = 3;
  result.timings.vote = 1.5;
  result.timings.total = 2.5;
  return result;
}

TEST(ResultJson, WritesTheDocumentedKeysAndReadsBack) {
  TempDir dir;
  const core::DetectionResult result = handMadeResult();
  writeResultJson(dir / "r.json", result, {.cloudPath = "c.ply", .skeletonPath = "s.cg", .pointCount = 50});

  const nlohmann::json json = nlohmann::json::parse(readText(dir / "r.json"));
  EXPECT_EQ(json["format"], "symskel-result");
  EXPECT_EQ(json["version"], 1);
  EXPECT_EQ(json["source"]["points"], 50);
  EXPECT_TRUE(json["source"]["surface_map"].is_null());
  EXPECT_EQ(json["params"].size(), core::parameterTable().size());
  EXPECT_EQ(json["params"]["similarity.threshold"], 0.07);
  EXPECT_EQ(json["regions"][2]["kind"], "self");
  EXPECT_TRUE(json["regions"][2]["partner"].is_null());
  EXPECT_EQ(json["stats"]["scm_covered_samples"], 3);
  EXPECT_EQ(json["stats"]["count_scores"], nlohmann::json({0.5, 0.9}));
  EXPECT_EQ(json["timings_ms"]["point_map"], 0.0);
  EXPECT_EQ(json["timings_ms"]["total"], 2.5);
  EXPECT_EQ(json["clusters"], nlohmann::json({0, 0, 1, -1})) << "the orbits, after merging";
  EXPECT_EQ(json["spectral_clusters"], nlohmann::json({0, 2, 1, -1}));
  for (const char* key : {"skeleton", "symmetric_node_pairs", "axis_nodes", "samples", "sample_nodes", "clusters",
                          "spectral_clusters", "regions", "point_pairs", "stats", "timings_ms"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }

  const StoredResult back = readResultJson(dir / "r.json");
  EXPECT_EQ(back.params, result.params);
  EXPECT_EQ(back.skeleton.nodes, result.skeleton->refined.skeleton.nodes);
  EXPECT_EQ(back.skeleton.edges, result.skeleton->refined.skeleton.edges);
  EXPECT_EQ(back.symmetricNodePairs, (std::vector<std::array<double, 3>>{{1, 2, 5.5}}));
  EXPECT_EQ(back.axisNodes, std::vector<int>{0});
  EXPECT_EQ(back.samples, result.sampling->samples);
  EXPECT_EQ(back.sampleNodes, result.sampling->sampleNode);
  EXPECT_EQ(back.clusters, result.regions->clusterOfSample);
  ASSERT_EQ(back.regions.size(), 3u);
  EXPECT_EQ(back.regions[1].samples, std::vector<int>{20});  // input indices, not sample indices
  EXPECT_EQ(back.regions[1].partner, 0);
  EXPECT_EQ(back.regions[2].kind, core::RegionKind::Self);
  EXPECT_EQ(back.regions[2].partner, -1);
  EXPECT_EQ(back.pointPairs, (std::vector<std::pair<int, int>>{{10, 20}, {20, 10}, {40, 30}}));
}

TEST(ResultJson, CancelledRunWritesEmptyArrays) {
  TempDir dir;
  writeResultJson(dir / "r.json", core::DetectionResult{}, {});
  const StoredResult back = readResultJson(dir / "r.json");
  EXPECT_TRUE(back.skeleton.nodes.empty());
  EXPECT_TRUE(back.samples.empty() && back.regions.empty() && back.pointPairs.empty());
  const nlohmann::json json = nlohmann::json::parse(readText(dir / "r.json"));
  EXPECT_TRUE(json["stats"]["eigenvalues"].is_array());
}

TEST(ResultJson, RefusesToOverwriteAnInput) {
  TempDir dir;
  const auto input = dir.write("cloud.xyz", "1 2 3\n");
  EXPECT_THROW(writeResultJson(input, handMadeResult(), {}, {input}), OutputError);
  EXPECT_EQ(readText(input), "1 2 3\n");
}

TEST(ResultJsonRejects, WrongFormatVersionMissingKeyAndMalformed) {
  TempDir dir;
  EXPECT_THAT(inputErrorOf([&] { (void)readResultJson(dir.write("a.json", R"({"format": "other", "version": 1})")); }),
              HasSubstr("a.json: expected \"format\": \"symskel-result\", found \"other\""));
  EXPECT_THAT(
      inputErrorOf([&] { (void)readResultJson(dir.write("b.json", R"({"format": "symskel-result", "version": 2})")); }),
      HasSubstr("b.json: unsupported version 2"));
  writeResultJson(dir / "c.json", handMadeResult(), {});
  nlohmann::json json = nlohmann::json::parse(readText(dir / "c.json"));
  json.erase("samples");
  dir.write("c.json", json.dump());
  EXPECT_THAT(inputErrorOf([&] { (void)readResultJson(dir / "c.json"); }), HasSubstr("c.json: missing key 'samples'"));
  json["samples"] = "none";
  dir.write("d.json", json.dump());
  EXPECT_THAT(inputErrorOf([&] { (void)readResultJson(dir / "d.json"); }), HasSubstr("d.json: key 'samples': "));
  EXPECT_THAT(inputErrorOf([&] { (void)readResultJson(dir.write("e.json", "{\"format\": ")); }),
              HasSubstr("e.json: byte 12: "));
}

// ---- parameter files -----------------------------------------------------------------------------------------

TEST(ParamsJson, RoundTrip) {
  TempDir dir;
  core::Params params;
  params.similarity.threshold = 0.0625;
  params.sampling.sampleCount = 1234;
  params.vote.detectAxis = false;
  params.scm.neighbourhood = core::Neighbourhood::Knn;
  writeParamsJson(dir / "p.json", params);
  EXPECT_EQ(readParamsJson(dir / "p.json", core::Params{}), params);
}

TEST(ParamsJson, NestedDottedAndPreset) {
  TempDir dir;
  const core::Params nested = readParamsJson(
      dir.write("n.json",
                R"({"similarity": {"threshold": 0.06}, "sampling.count": 1500.0, "point_map": {"window": 0.2}})"),
      core::Params{});
  EXPECT_EQ(nested.similarity.threshold, 0.06);
  EXPECT_EQ(nested.sampling.sampleCount, 1500);
  EXPECT_EQ(nested.pointMap.windowRadius, 0.2);

  const core::Params paper = readParamsJson(dir.write("p.json", R"({"preset": "paper", "scm.k": 12})"), core::Params{});
  core::Params expected = core::presetParams("paper");
  expected.scm.k = 12;
  EXPECT_EQ(paper, expected);
}

TEST(ParamsJsonRejects, UnknownNameWrongTypeAndMalformed) {
  TempDir dir;
  EXPECT_THROW((void)readParamsJson(dir.write("u.json", R"({"similarity.treshold": 0.1})"), {}), ParameterError);
  EXPECT_THROW((void)readParamsJson(dir.write("i.json", R"({"sampling.count": 1500.5})"), {}), ParameterError);
  EXPECT_THROW((void)readParamsJson(dir.write("b.json", R"({"vote.axis": "yes"})"), {}), ParameterError);
  EXPECT_THROW((void)readParamsJson(dir.write("r.json", R"({"vote.threshold": 7})"), {}), ParameterError);
  // What the file says is a parameter error whatever is wrong with it, syntax included (one exit code).
  const auto parameterErrorOf = [](auto&& read) -> std::string {
    try {
      read();
    } catch (const ParameterError& error) {
      return error.what();
    }
    return "no ParameterError";
  };
  EXPECT_THAT(parameterErrorOf([&] { (void)readParamsJson(dir.write("m.json", "{\"scm.k\": }"), {}); }),
              HasSubstr("m.json: byte 11: "));
  EXPECT_THAT(parameterErrorOf([&] { (void)readParamsJson(dir.write("a.json", "[1, 2]"), {}); }),
              HasSubstr("a.json: expected a JSON object of parameters, found array"));
  // A key given twice is refused (JSON leaves it to the reader; the last one silently won): in one object only.
  EXPECT_THAT(parameterErrorOf([&] {
                (void)readParamsJson(dir.write("d.json", "{\"vote.threshold\": 0.4,\n\"vote.threshold\": 0.6}"), {});
              }),
              HasSubstr("d.json:2: key 'vote.threshold' is given twice in one object (first on line 1)"));
  EXPECT_THAT(parameterErrorOf([&] {
                (void)readParamsJson(
                    dir.write("n.json", R"({"vote": {"threshold": 0.4}, "x": {"vote": 1, "vote": 2}})"), {});
              }),
              HasSubstr("key 'vote' is given twice"));
  EXPECT_THAT(parameterErrorOf([&] {
                (void)readParamsJson(dir.write("b.json", R"({"vote.threshold": 0.4, "vote": {"threshold": 0.9}})"), {});
              }),
              HasSubstr("b.json: parameter 'vote.threshold' is given twice (once dotted, once nested in its section)"));
  const core::Params nested =
      readParamsJson(dir.write("s.json", R"({"vote": {"threshold": 0.4}, "profile": {"threshold": 0.2}})"), {});
  EXPECT_EQ(nested.vote.threshold, 0.4);
  EXPECT_EQ(nested.profile.threshold, 0.2);
  // Reading it is not: a missing file is unusable input.
  EXPECT_THROW((void)readParamsJson(dir.path() / "none.json", {}), InputError);
}

TEST(ParameterTableJson, ListsEveryParameter) {
  const nlohmann::json json = nlohmann::json::parse(parameterTableJson(core::Params{}));
  const auto table = core::parameterTable();
  ASSERT_EQ(json["parameters"].size(), table.size());
  for (std::size_t i = 0; i < table.size(); ++i) {
    const nlohmann::json& entry = json["parameters"][i];
    EXPECT_EQ(entry["name"], table[i].name);
    for (const char* key : {"type", "default", "paper", "unit", "section", "description", "min", "max"}) {
      EXPECT_TRUE(entry.contains(key)) << table[i].name << " " << key;
    }
    EXPECT_EQ(entry.contains("choices"), table[i].type == core::ParamType::Choice) << table[i].name;
  }
}

}  // namespace
}  // namespace symskel::io
