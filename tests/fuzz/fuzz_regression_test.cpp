// The fuzz inputs kept in the repository, read as the fuzz targets read them (fuzz_readers.h): the seed corpus
// (corpus/<target>/) and every input that once broke a reader (regressions/<target>/, kept after the fix). A file
// named ok-* must be accepted by the target's main reader, a file named bad-* refused with a one-line message
// naming the file; no file may make any of the target's readers crash or throw anything but a symskel::Error.
#include "fuzz_readers.h"
#ifdef SYMSKEL_FUZZ_SESSION
#include "session_reader.h"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace symskel::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kInputs = SYMSKEL_FUZZ_INPUTS;

std::vector<const FuzzReader*> readers() {
  std::vector<const FuzzReader*> all;
  for (const FuzzReader& reader : ioReaders()) all.push_back(&reader);
#ifdef SYMSKEL_FUZZ_SESSION
  all.push_back(&sessionReader());
#endif
  return all;
}

std::string bytesOf(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The files of `folder`/`target`, sorted (none if the folder does not exist).
std::vector<fs::path> inputsOf(const std::string& folder, const std::string& target) {
  std::vector<fs::path> files;
  const fs::path dir = kInputs / folder / target;
  if (!fs::is_directory(dir)) return files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

class FuzzInputs : public testing::TestWithParam<const FuzzReader*> {};

TEST_P(FuzzInputs, AreAcceptedOrRefusedAsNamed) {
  const FuzzReader& reader = *GetParam();
  const std::vector<fs::path> seeds = inputsOf("corpus", reader.name);
  EXPECT_GE(seeds.size(), 3u) << "the seed corpus of '" << reader.name << "' has too few files";
  std::vector<fs::path> files = seeds;
  for (const fs::path& file : inputsOf("regressions", reader.name)) files.push_back(file);
  for (const fs::path& path : files) {
    SCOPED_TRACE(path.string());
    const std::string name = path.filename().string();
    const bool ok = name.rfind("ok-", 0) == 0;
    ASSERT_TRUE(ok || name.rfind("bad-", 0) == 0) << "a fuzz input's name starts with ok- or bad-";
    FuzzOutcome outcome;
    ASSERT_NO_THROW(outcome = runReader(reader, bytesOf(path)));
    if (ok) {
      EXPECT_TRUE(outcome.accepted) << (outcome.errors.empty() ? "" : outcome.errors.front());
    } else {
      EXPECT_FALSE(outcome.accepted);
      EXPECT_FALSE(outcome.errors.empty());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Readers, FuzzInputs, testing::ValuesIn(readers()),
                         [](const testing::TestParamInfo<const FuzzReader*>& info) { return info.param->name; });

TEST(FuzzInputFolders, NameKnownTargets) {
  std::set<std::string> names;
  for (const FuzzReader* reader : readers()) names.insert(reader->name);
  for (const std::string folder : {"corpus", "regressions"}) {
    if (!fs::is_directory(kInputs / folder)) continue;
    for (const fs::directory_entry& entry : fs::directory_iterator(kInputs / folder)) {
      const std::string target = entry.path().filename().string();
#ifndef SYMSKEL_FUZZ_SESSION
      if (target == "session") continue;  // read by the studio's session reader, built with the studio only
#endif
      EXPECT_TRUE(names.count(target)) << folder << "/" << target << " is no fuzz target";
    }
  }
}

}  // namespace
}  // namespace symskel::fuzz
