#include "symskel/core/params.h"

#include "symskel/core/error.h"

#include <gtest/gtest.h>

#include <set>

namespace symskel::core {
namespace {

TEST(Params, TableNamesAreUniqueAndDocumented) {
  std::set<std::string> names;
  for (const ParamInfo& info : parameterTable()) {
    EXPECT_TRUE(names.insert(info.name).second) << info.name;
    EXPECT_FALSE(info.section.empty()) << info.name;
    EXPECT_FALSE(info.description.empty()) << info.name;
    EXPECT_FALSE(info.paperValue.empty()) << info.name;
    EXPECT_NE(info.name.find('.'), std::string::npos) << info.name;
  }
  EXPECT_GT(names.size(), 30u);
}

TEST(Params, EveryValueRoundTripsThroughText) {
  const Params defaults;
  for (const ParamInfo& info : parameterTable()) {
    Params changed;
    const ParamValue value = info.get(defaults);
    setParameter(changed, info.name, formatParameterValue(value));
    EXPECT_EQ(info.get(changed), value) << info.name;
  }
}

TEST(Params, SetByNameReachesTheOptions) {
  Params p;
  setParameter(p, "similarity.threshold", "0.1");
  EXPECT_DOUBLE_EQ(p.similarity.threshold, 0.1);
  setParameter(p, "branch.enabled", "off");
  EXPECT_FALSE(p.branch.enabled);
  setParameter(p, "support.domain", "all");
  EXPECT_EQ(p.support.domain, SupportDomain::AllPairs);
  setParameter(p, "sampling.count", "500");
  EXPECT_EQ(p.sampling.sampleCount, 500);
  setParameter(p, "spectral.count_method", "manual");
  EXPECT_EQ(p.spectral.countMethod, ClusterCount::Manual);
  setParameter(p, "vote.threshold", "1");  // an integer for a double parameter
  EXPECT_DOUBLE_EQ(p.vote.threshold, 1.0);
}

TEST(Params, BadNamesAndValuesAreRejectedWithTheName) {
  Params p;
  EXPECT_THROW(setParameter(p, "similarity.treshold", "0.1"), ParameterError);
  try {
    setParameter(p, "similarity.treshold", "0.1");
  } catch (const ParameterError& error) {
    EXPECT_NE(std::string(error.what()).find("similarity.threshold"), std::string::npos) << error.what();
  }
  EXPECT_THROW(setParameter(p, "similarity.threshold", "abc"), ParameterError);
  EXPECT_THROW(setParameter(p, "similarity.threshold", "-1"), ParameterError);
  EXPECT_THROW(setParameter(p, "similarity.threshold", "nan"), ParameterError);
  EXPECT_THROW(setParameter(p, "sampling.count", "2.5"), ParameterError);
  EXPECT_THROW(setParameter(p, "branch.enabled", "maybe"), ParameterError);
  EXPECT_THROW(setParameter(p, "support.domain", "some"), ParameterError);
  EXPECT_EQ(p, Params{});  // nothing changed by the failed calls
}

TEST(Params, PaperPresetIsTheLiteralVariant) {
  const Params paper = paperParams();
  EXPECT_EQ(paper.support.domain, SupportDomain::AllPairs);
  EXPECT_EQ(paper.support.deviation, DeviationForm::Signed);
  EXPECT_DOUBLE_EQ(paper.vote.threshold, 0.1);
  EXPECT_DOUBLE_EQ(paper.scm.sigma, 0.01);
  EXPECT_EQ(paper.pointMap.method, PointMapMethod::ScmArgmax);
  // Values the paper states are SymSkel's defaults too.
  EXPECT_DOUBLE_EQ(paper.similarity.threshold, Params{}.similarity.threshold);
  EXPECT_DOUBLE_EQ(paper.profile.threshold, 0.1);
  EXPECT_DOUBLE_EQ(paper.support.fraction, 1e-4);
  EXPECT_DOUBLE_EQ(paper.refine.spacingFraction, 0.01);
  EXPECT_DOUBLE_EQ(paper.spectral.diffusionTime, 20);
  EXPECT_EQ(presetParams("paper"), paper);
  EXPECT_EQ(presetParams("default"), Params{});
  EXPECT_THROW((void)presetParams("fast"), ParameterError);
}

}  // namespace
}  // namespace symskel::core
