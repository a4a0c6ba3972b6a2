// Issue 25 ("Hardening, round two"), run against the real binary: outputs that are not regular files, deeply
// nested JSON, memory running out (ulimit -v), reads of FIFOs, devices and huge files, tiny skeletons of huge
// cost, and control characters in messages. Every run here ends in well under a second once fixed; the runs
// that used to hang have a timeout, so that a regression fails instead of stopping the suite.
#include "hardening.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;  // for posix_spawn

namespace symskel::cli::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

// ---- 1. outputs that are not regular files -----------------------------------------------------------------

TEST_F(CliHardening, AFifoAsOutIsRefusedBeforeAnyWorkAndLeftInPlace) {
  const fs::path fifo = m_scratch / "out.json";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const RunResult run = detect({"--skeleton", kSkeleton.string(), "--out", fifo.string()});
  expectOneLineError(run, 2, "--out " + fifo.string() + ": is a FIFO (named pipe), expected a regular file");
  EXPECT_TRUE(fs::is_fifo(fifo));
  const RunResult labels = detect({"--skeleton", kSkeleton.string(), "--out", out(), "--labels", fifo.string()});
  expectOneLineError(labels, 2, "--labels");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_FALSE(fs::exists(m_scratch / "r.json"));
}

// A device node (the null device made here, not the system's): written through, never replaced; any other
// device is refused.
TEST_F(CliHardening, TheNullDeviceIsWrittenThroughAndOtherDevicesAreRefused) {
  const fs::path null = m_scratch / "null";
  const fs::path zero = m_scratch / "zero";
  if (::mknod(null.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0 ||
      ::mknod(zero.c_str(), S_IFCHR | 0666, makedev(1, 5)) != 0) {
    GTEST_SKIP() << "cannot make device nodes here (not root)";
  }
  const RunResult run = detect({"--skeleton", kSkeleton.string(), "--out", null.string()});
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(fs::is_character_file(null));
  const RunResult device = detect({"--skeleton", kSkeleton.string(), "--out", zero.string()});
  expectOneLineError(device, 2, "is a character device");
  EXPECT_TRUE(fs::is_character_file(zero));
}

TEST_F(CliHardening, ASymlinkedOutWritesItsTargetAndKeepsTheLinkAndTheMode) {
  fs::create_directory(m_scratch / "real");
  const fs::path target = m_scratch / "real" / "result.json";
  writeText(target, "{}\n");
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write);
  fs::create_symlink("real/result.json", m_scratch / "link.json");
  const RunResult run = detect({"--skeleton", kSkeleton.string(), "--out", (m_scratch / "link.json").string()});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(fs::is_symlink(m_scratch / "link.json"));
  EXPECT_THAT(readText(target), HasSubstr("symskel-result"));
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::mask, fs::perms::owner_read | fs::perms::owner_write);
  for (const auto& entry : fs::directory_iterator(m_scratch / "real")) {
    EXPECT_EQ(entry.path().filename(), "result.json") << "left behind";
  }
}

// A link to a missing file would have the run create a file wherever the link points (a planted link to /dev/sda
// or into /etc, as root): refused before any work.
TEST_F(CliHardening, ADanglingSymlinkAsOutIsRefusedAndNothingIsCreated) {
  fs::create_symlink("planted.json", m_scratch / "dangling.json");
  const RunResult run = detect({"--skeleton", kSkeleton.string(), "--out", (m_scratch / "dangling.json").string()});
  expectOneLineError(run, 2, "which does not exist");
  EXPECT_TRUE(fs::is_symlink(m_scratch / "dangling.json"));
  EXPECT_FALSE(fs::exists(m_scratch / "planted.json"));
}

// ---- 2. deeply nested JSON ---------------------------------------------------------------------------------

// A parameter file is a parameter error (exit 2) whatever is wrong in it; the other JSON inputs exit 3.
TEST_F(CliHardening, DeeplyNestedJsonIsRefusedWithAMessageNotACrash) {
  const std::size_t depth = 100000;
  const fs::path arrays = m_scratch / "arrays.json";
  writeText(arrays, "{\"sampling.count\": " + std::string(depth, '[') + std::string(depth, ']') + "}");
  expectOneLineError(detect({"--skeleton", kSkeleton.string(), "--params", arrays.string(), "--out", out()}), 2,
                     "arrays.json: byte ");
  std::string objects;
  for (int i = 0; i < 15000; ++i) objects += "{\"a\":";
  objects += "1" + std::string(15000, '}');
  const fs::path nested = m_scratch / "objects.json";
  writeText(nested, objects);
  const RunResult run = detect({"--skeleton", kSkeleton.string(), "--params", nested.string(), "--out", out()});
  expectOneLineError(run, 2, "nesting deeper than 64 levels");

  const fs::path joints = m_scratch / "deep.joints.json";
  writeText(joints, "{\"joints\": " + std::string(depth, '[') + std::string(depth, ']') + "}");
  expectOneLineError(detect({"--skeleton", joints.string(), "--out", out()}), 3, "deep.joints.json:1: nesting");

  const fs::path result = m_scratch / "deep-result.json";
  writeText(result, "{\"format\": " + std::string(depth, '[') + std::string(depth, ']') + "}");
  const RunResult eval = runSymskelIn(
      "", {"eval", "--cloud", kCloud.string(), "--result", result.string(), "--truth", "none.txt"}, m_scratch, kHang);
  expectOneLineError(eval, 3, "deep-result.json: byte ");
}

TEST_F(CliHardening, AHugeJsonValueIsShownCutInTheMessage) {
  std::string values = "[0";
  for (int i = 1; i < 100000; ++i) values += "," + std::to_string(i);
  const fs::path params = m_scratch / "huge.json";
  writeText(params, "{\"sampling.count\": " + values + "]}");
  const RunResult run = detect({"--skeleton", kSkeleton.string(), "--params", params.string(), "--out", out()});
  expectOneLineError(run, 2, "huge.json: parameter 'sampling.count': expected an integer, found [0,1,2,");
  EXPECT_LT(run.err.size(), 300u) << run.err.substr(0, 300);
}

// ---- 3. memory running out ----------------------------------------------------------------------------------

// ulimit -v: the address-space limit is part of the memory the estimate compares with (it used to be ignored,
// the allocation then failed, and inside an OpenMP loop that was an abort). A 5,000-node skeleton without
// decimation needs some 600 MB of N×N arrays.
TEST_F(CliHardening, TheAddressSpaceLimitIsHonouredWithAMessageNotAnAbort) {
  if (kSanitized) GTEST_SKIP() << "a sanitizer build cannot run under ulimit -v";
  std::string nodes = "1\t0\t0\t0\n";
  std::string bones;
  for (int i = 2; i <= 5000; ++i) {
    nodes += std::to_string(i) + "\t" + std::to_string(0.01 * i) + "\t" + std::to_string(i % 2) + "\t0\n";
    bones += std::to_string(i - 1) + "\t" + std::to_string(i) + "\n";
  }
  bones += "2500\t5000\n";  // a junction, so that the path is not refused for lacking one
  const fs::path skeleton = m_scratch / "dense.tgf";
  writeText(skeleton, nodes + "#\n" + bones);
  // --any-skeleton: a path along x, ten times the cloud's size; the memory bound is what is tested here.
  const RunResult run =
      detect({"--skeleton", skeleton.string(), "--any-skeleton", "--out", out(), "--set", "refine.decimate=false"},
             addressSpaceLimit(400000));
  expectOneLineError(run, 3, "dense.tgf: the skeleton has 5000 nodes");
  EXPECT_THAT(run.err, HasSubstr("available"));
  EXPECT_FALSE(fs::exists(m_scratch / "r.json"));
}

// An address-space limit below what the process and its threads reserve leaves no memory at all: said so, not
// "1 bytes available" (the sentinel that stands for none, 0 meaning no limit).
TEST_F(CliHardening, AnAddressSpaceLimitThatLeavesNothingSaysSo) {
  if (kSanitized) GTEST_SKIP() << "a sanitizer build cannot run under ulimit -v";
  const RunResult run = detect({"--skeleton", kSkeleton.string(), "--out", out()}, addressSpaceLimit(50000));
  expectOneLineError(run, 3, "none left under the process's limits (ulimit -v");
  EXPECT_THAT(run.err, Not(HasSubstr("1 bytes")));
  EXPECT_FALSE(fs::exists(m_scratch / "r.json"));
}

// SYMSKEL_MEMORY_LIMIT bounds the skeleton extraction too (it ran to 100 MB under a 10M limit, its candidates'
// detections then failing their own checks one by one): checked before it starts.
TEST_F(CliHardening, TheMemoryLimitBoundsTheSkeletonExtraction) {
  const RunResult run =
      runSymskelIn("export SYMSKEL_MEMORY_LIMIT=20M",
                   {"skeletonize", "--cloud", kElephant.string(), "--out", (m_scratch / "s.cg").string(), "--quiet"},
                   m_scratch, kHang);
  expectOneLineError(run, 3, "elephant.obj: skeleton extraction: contracting 6034 of its 6034 points needs about");
  EXPECT_THAT(run.err, HasSubstr("20 MB available"));
  EXPECT_FALSE(fs::exists(m_scratch / "s.cg"));
}

// ---- 4. bounded reads -----------------------------------------------------------------------------------------

TEST_F(CliHardening, FifosAndDevicesAsInputsAreRefusedWithoutWaiting) {
  const fs::path fifo = m_scratch / "pipe.cg";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expectOneLineError(detect({"--skeleton", fifo.string(), "--out", out()}), 3,
                     "pipe.cg: expected a regular file, found a FIFO (named pipe)");
  const fs::path cloudFifo = m_scratch / "pipe.xyz";
  ASSERT_EQ(::mkfifo(cloudFifo.c_str(), 0600), 0);
  expectOneLineError(detect({"--skeleton", kSkeleton.string(), "--out", out()}, {}, cloudFifo), 3, "pipe.xyz");
  const RunResult params = detect({"--skeleton", kSkeleton.string(), "--params", "/dev/zero", "--out", out()});
  expectOneLineError(params, 3, "/dev/zero: expected a regular file, found a character device");
  EXPECT_FALSE(fs::exists(m_scratch / "r.json"));
}

// Sparse files: no disk space, but 8 GB and 1 GB to whoever reads them whole. Under a 300 MB address space, as
// reading them used to need more.
TEST_F(CliHardening, HugeFilesAreRefusedBySizeOrByTheirFirstBytes) {
  const fs::path params = m_scratch / "sparse.json";
  writeText(params, "");
  fs::resize_file(params, std::uintmax_t{8} << 30);
  expectOneLineError(detect({"--skeleton", kSkeleton.string(), "--params", params.string(), "--out", out()},
                            addressSpaceLimit(300000)),
                     2, "sparse.json: the file is 8.0 GB, more than the 1.0 MB a parameter file may have");
  const fs::path skeleton = m_scratch / "zeros.cg";
  writeText(skeleton, "");
  fs::resize_file(skeleton, std::uintmax_t{1} << 30);
  expectOneLineError(detect({"--skeleton", skeleton.string(), "--out", out()}, addressSpaceLimit(300000)), 3,
                     "zeros.cg: the file is 1.0 GB, more than the 256 MB a skeleton file may have");
  const fs::path cloud = m_scratch / "zeros.ply";
  writeText(cloud, "");
  fs::resize_file(cloud, std::uintmax_t{1} << 30);
  expectOneLineError(detect({"--skeleton", kSkeleton.string(), "--out", out()}, addressSpaceLimit(300000), cloud), 3,
                     "zeros.ply: expected 'ply' on the first line");
  const fs::path text = m_scratch / "zeros.xyz";
  writeText(text, "");
  fs::resize_file(text, std::uintmax_t{1} << 30);
  expectOneLineError(detect({"--skeleton", kSkeleton.string(), "--out", out()}, addressSpaceLimit(300000), text), 3,
                     "zeros.xyz: byte 0: a NUL byte: expected a text file");
}

// ---- 5. tiny inputs of huge cost ------------------------------------------------------------------------------

// A 61-node star (60 equal arms: every candidate pair supports every other) and a complete graph on 30 nodes,
// a few kB each: more than 100 s and several GB before, now refused at once naming the bound.
TEST_F(CliHardening, PathologicalSkeletonsAreRefusedNamingTheBound) {
  const RunResult star = detect({"--skeleton", starSkeleton(60).string(), "--out", out()}, {}, kElephant);
  expectOneLineError(star, 3, "star60.tgf: Symmetry-Support filter (§3.3.4): ");
  EXPECT_THAT(star.err, HasSubstr("docs/cli.md: Limits"));
  const RunResult complete = detect({"--skeleton", starSkeleton(30, true).string(), "--out", out()}, {}, kElephant);
  expectOneLineError(complete, 3, "complete30.tgf: refined at the spacing h = ");
  EXPECT_THAT(complete.err, HasSubstr("more than the 5000 the detection is bounded to"));
  EXPECT_FALSE(fs::exists(m_scratch / "r.json"));
  // A star of 300 equal arms at a coarse spacing passes the support-test bound, and its support lists would have
  // taken 10 s and 3 GB before the deviation bound refused it: now refused as the lists reach that bound.
  std::string starNodes = "1 0 60 0\n";
  std::string starBones;
  for (int k = 0; k < 300; ++k) {
    const double angle = 2 * std::numbers::pi * k / 300;
    starNodes += std::to_string(k + 2) + " " + std::to_string(30 * std::cos(angle)) + " " +
                 std::to_string(60 + 30 * std::sin(angle)) + " 0\n";
    starBones += "1 " + std::to_string(k + 2) + "\n";
  }
  const fs::path planarStar = m_scratch / "star300.tgf";
  writeText(planarStar, starNodes + "#\n" + starBones);
  const auto started = std::chrono::steady_clock::now();
  const RunResult wide =
      detect({"--skeleton", planarStar.string(), "--any-skeleton", "--set", "refine.spacing=0.15", "--out", out()}, {},
             kElephant);
  expectOneLineError(wide, 3, "star300.tgf: Symmetry-Support filter (§3.3.4): the intrinsic deviations (Eq. 2)");
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(60)) << "a sanity bound, not a timing";
  // Parameters in range whose product is not: 500 eigenpairs of every point of the elephant as a sample ran for
  // more than 20 s in the eigensolver; refused by its work bound (2,000 samples with 500 eigenpairs still run).
  const RunResult eigen = detect({"--skeleton", kSkeleton.string(), "--set", "spectral.eigenpairs=500", "--set",
                                  "sampling.count=10000000", "--out", out()},
                                 {}, kElephant);
  expectOneLineError(eigen, 2, "spectral.eigenpairs: 500 eigenpairs of 6034 samples give the eigensolver");
  // Without a skeleton the same refusal comes before the extraction, not after its seconds: no stage of the
  // extraction is reported (the run is not --quiet) before the one error line.
  const RunResult early = runSymskelIn({},
                                       {"detect", "--cloud", kElephant.string(), "--set", "spectral.eigenpairs=500",
                                        "--set", "sampling.count=10000000", "--out", out()},
                                       m_scratch, kHang);
  expectOneLineError(early, 2, "spectral.eigenpairs: 500 eigenpairs of 6034 samples give the eigensolver");
  EXPECT_THAT(early.err, Not(HasSubstr("symskel: contraction"))) << early.err;
  // A good skeleton made too dense by the spacing asked: the parameter is named (exit 2), not the skeleton.
  const RunResult dense = detect({"--skeleton", kSkeleton.string(), "--set", "refine.spacing=0.0001", "--out", out()});
  expectOneLineError(dense, 2, "refine.spacing: 0.0001 of the maximal path length (§3.1) would refine the skeleton");
  EXPECT_THAT(dense.err, HasSubstr("use a larger refine.spacing (the default 0.01)"));
  EXPECT_FALSE(fs::exists(m_scratch / "r.json"));
  // A binary tree of depth 10 (2,047 nodes, 1,024 ends; about 100 kB): about 40 s in the Distance-Profile step before
  // the support bound refused it.
  const RunResult tree = detect({"--skeleton", treeSkeleton(10).string(), "--out", out()}, {}, kElephant);
  expectOneLineError(tree, 3, "tree10.tgf: Distance-Profile filter (§3.3.3): ");
  EXPECT_THAT(tree.err, HasSubstr("1024 terminal nodes"));
  // A star of six arms is an ordinary input.
  const RunResult six = detect({"--skeleton", starSkeleton(6).string(), "--out", out()}, {}, kElephant);
  EXPECT_EQ(six.exitCode, 0) << six.err;
}

// A kNN neighbourhood as large as the samples (scm.k in range, 100000): 1.3·10⁹ sample-pair visits, over a minute
// and gigabytes before; refused in well under a second, naming scm.k. Under a memory limit a smaller one is
// refused by its estimate, and runs when the limit allows it.
TEST_F(CliHardening, AnScmOfHugeNeighbourhoodsIsRefusedNamingScmK) {
  const std::vector<std::string> knn = {
      "--skeleton", (samplesDir() / "elephant.tgf").string(), "--set", "scm.neighbourhood=knn", "--out", out()};
  std::vector<std::string> huge = knn;
  huge.insert(huge.end(), {"--set", "scm.k=100000"});
  const RunResult refused = detect(huge, {}, kElephant);
  expectOneLineError(refused, 2, "scm.k: a kNN neighbourhood of 100000 samples");
  EXPECT_THAT(refused.err, HasSubstr("sample-pair visits"));
  std::vector<std::string> large = knn;
  large.insert(large.end(), {"--set", "scm.k=500"});
  const RunResult overLimit = detect(large, "export SYMSKEL_MEMORY_LIMIT=40M", kElephant);
  expectOneLineError(overLimit, 2, "the SCM needs about");
  EXPECT_FALSE(fs::exists(out()));
  const RunResult fits = detect(large, "export SYMSKEL_MEMORY_LIMIT=200M", kElephant);
  EXPECT_EQ(fits.exitCode, 0) << fits.err;
}

// 300 holes took 5.35 s (40 s with completion.icp_iterations at 1000): a run fills at most 100, and ICP runs at most
// 200 iterations.
TEST_F(CliHardening, ACompletionOfHundredsOfHolesIsRefused) {
  std::vector<std::string> arguments = {"complete",
                                        "--cloud",
                                        kElephant.string(),
                                        "--skeleton",
                                        (samplesDir() / "elephant.tgf").string(),
                                        "--out",
                                        (m_scratch / "c.ply").string()};
  for (int h = 0; h < 101; ++h) arguments.insert(arguments.end(), {"--hole", "sphere:0," + std::to_string(h) + ",0,3"});
  const RunResult many = runSymskelIn({}, arguments, m_scratch, kHang);
  expectOneLineError(many, 3, "101 holes, more than the 100 one completion fills");
  EXPECT_FALSE(fs::exists(m_scratch / "c.ply"));
  const RunResult icp =
      runSymskelIn({},
                   {"complete", "--cloud", kElephant.string(), "--set", "completion.icp_iterations=1000", "--hole",
                    "sphere:0,0,0,3", "--out", (m_scratch / "c.ply").string()},
                   m_scratch, kHang);
  expectOneLineError(icp, 2, "completion.icp_iterations: value 1000 is outside [0, 200]");
}

// ---- 6. terminal-safe messages --------------------------------------------------------------------------------

/// True if `text` holds a byte a terminal acts on: C0 but the line break, DEL, or the 8-bit CSI.
bool hasRawControls(const std::string& text) {
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && byte != '\n') || byte == 0x7F || byte == 0x9B) return true;
  }
  return false;
}

TEST_F(CliHardening, ControlCharactersInMessagesAreEscaped) {
  // A file name with ESC and BEL.
  const std::string name = "evil\x1b]0;title\x07.cg";
  const RunResult missing = detect({"--skeleton", (m_scratch / name).string(), "--out", out()});
  expectOneLineError(missing, 3, "evil\\x1b]0;title\\x07.cg: no such file");
  EXPECT_FALSE(hasRawControls(missing.err));
  // A JSON string with escape sequences: ESC (C0) and the CSI of C1 (U+009B, two bytes in UTF-8).
  const fs::path params = m_scratch / "p.json";
  writeText(params, "{\"preset\": \"\\u001b[31m\\u009b[2Jred\"}");
  const RunResult preset = detect({"--skeleton", kSkeleton.string(), "--params", params.string(), "--out", out()});
  EXPECT_EQ(preset.exitCode, 2) << preset.err;
  EXPECT_THAT(preset.err, HasSubstr("\\xc2\\x9b[2Jred"));
  EXPECT_FALSE(hasRawControls(preset.err));
  EXPECT_THAT(preset.err, Not(HasSubstr("\xc2\x9b")));
  // An argument with ESC, DEL and a lone 8-bit CSI.
  const RunResult argument = detect({"--skeleton", kSkeleton.string(), "--set", "x\x1b[2J\x7f\x9b=1", "--out", out()});
  EXPECT_EQ(argument.exitCode, 2) << argument.err;
  EXPECT_THAT(argument.err, HasSubstr("'x\\x1b[2J\\x7f\\x9b'"));  // every byte named, none shown as '?'
  EXPECT_THAT(argument.err, Not(HasSubstr("?")));
  EXPECT_FALSE(hasRawControls(argument.err));
  // File excerpts: DEL, the 8-bit CSI (a lone byte, and as UTF-8 U+009B), a byte that is not UTF-8; é stays.
  const fs::path cloud = m_scratch / "bad.xyz";
  writeText(cloud, "1 2 3\n\x7f\x9b\xc2\x9b\xff\xc3\xa9 2 3\n");
  const RunResult excerpt = detect({"--skeleton", kSkeleton.string(), "--out", out()}, {}, cloud);
  expectOneLineError(excerpt, 3, "bad.xyz:2: ");
  EXPECT_THAT(excerpt.err, HasSubstr("\\x7f\\x9b\\xc2\\x9b\\xff\xc3\xa9"));
  EXPECT_FALSE(hasRawControls(excerpt.err));
  // A successful run's summary names its files (on stderr with --out -; on stdout otherwise), and the holes list:
  // ESC, BEL, a lone 8-bit CSI and the right-to-left override U+202E escaped there too.
  const fs::path oddCloud = m_scratch / "n\x1b[31m\x07\x9bx\xe2\x80\xae.obj";
  fs::copy_file(kElephant, oddCloud);
  const RunResult summary =
      runSymskel({"detect", "--cloud", oddCloud.string(), "--skeleton", kSkeleton.string(), "--out", "-"}, m_scratch);
  ASSERT_EQ(summary.exitCode, 0) << summary.err;
  EXPECT_THAT(summary.err, HasSubstr("n\\x1b[31m\\x07\\x9bx\\xe2\\x80\\xae.obj: 6034 points"));
  EXPECT_FALSE(hasRawControls(summary.err));
  EXPECT_THAT(summary.err, Not(HasSubstr("\xe2\x80\xae")));
  const RunResult holes = runSymskel(
      {"complete", "--cloud", oddCloud.string(), "--skeleton", kSkeleton.string(), "--holes", "list"}, m_scratch);
  ASSERT_EQ(holes.exitCode, 0) << holes.err;
  EXPECT_THAT(holes.out, HasSubstr("n\\x1b[31m\\x07\\x9bx"));
  EXPECT_FALSE(hasRawControls(holes.out));
}

// ---- 8. silently wrong results ------------------------------------------------------------------------------

TEST_F(CliHardening, ASkeletonAtOnePointIsRefusedEvenWithAnySkeleton) {
  std::string nodes;
  std::string bones;
  for (int i = 1; i <= 18; ++i) nodes += std::to_string(i) + " 0.1 0.2 0.3\n";
  for (int i = 1; i < 18; ++i) bones += std::to_string(i) + " " + std::to_string(i + 1) + "\n";
  bones += "5 12\n";
  const fs::path skeleton = m_scratch / "point.tgf";
  writeText(skeleton, nodes + "#\n" + bones);
  expectOneLineError(detect({"--skeleton", skeleton.string(), "--any-skeleton", "--out", out()}), 3,
                     "point.tgf: all 18 nodes lie at one point");
  EXPECT_FALSE(fs::exists(m_scratch / "r.json"));
}

// A surface map that sends every point to one node ran to confidence 1.00 and 4 of the elephant's 6 regions; it is
// refused, naming the map (the extraction's own map reaches every node).
TEST_F(CliHardening, AMapToAFewOfTheNodesIsRefused) {
  const fs::path map = m_scratch / "three.map";
  std::string text;
  for (int i = 0; i < 6034; ++i) text += "3\n";
  writeText(map, text);
  const RunResult run = detect(
      {"--skeleton", (samplesDir() / "elephant.tgf").string(), "--map", map.string(), "--out", out()}, {}, kElephant);
  expectOneLineError(run, 3, "three.map: it maps the cloud's points to only 1 of the 25 skeleton nodes");
  EXPECT_FALSE(fs::exists(out()));
  const RunResult anyway = detect(
      {"--skeleton", (samplesDir() / "elephant.tgf").string(), "--map", map.string(), "--any-skeleton", "--out", out()},
      {}, kElephant);
  EXPECT_EQ(anyway.exitCode, 0) << anyway.err;
}

TEST_F(CliHardening, ACloudBeyondTheRangeOfSquaredDistancesIsNamedSo) {
  std::string text;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    std::ostringstream line;
    line << unit(random) * 1e200 << ' ' << unit(random) * 1e200 << ' ' << unit(random) * 1e200 << '\n';
    text += line.str();
  }
  const fs::path cloud = m_scratch / "huge.xyz";
  writeText(cloud, text);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--out", out()},
        std::vector<std::string>{"--skeleton", kSkeleton.string(), "--any-skeleton", "--out", out()}}) {
    const RunResult run = detect(extra, {}, cloud);
    expectOneLineError(run, 3, "huge.xyz: ");
    EXPECT_THAT(run.err, HasSubstr("rescale the cloud"));
    EXPECT_THAT(run.err, Not(HasSubstr("coincide")));
  }
}

// ---- 9. diagnoses and late checks -----------------------------------------------------------------------------

TEST_F(CliHardening, AnythingWrongInAParameterFileIsExit2) {
  const fs::path params = m_scratch / "p.json";
  for (const std::string& text : {std::string("{"), std::string("[1, 2]"), std::string("{\"vote.threshold\": 1e400}"),
                                  std::string("{\"vote.threshold\": 2}"), std::string("{\"vote.threshold\": \"x\"}"),
                                  std::string("{\"nope\": 1}")}) {
    writeText(params, text);
    const RunResult run = detect({"--skeleton", kSkeleton.string(), "--params", params.string(), "--out", out()});
    expectOneLineError(run, 2, "p.json: ");
  }
  // Reading it is another matter: a missing file is unusable input.
  expectOneLineError(
      detect({"--skeleton", kSkeleton.string(), "--params", (m_scratch / "none.json").string(), "--out", out()}), 3,
      "none.json: no such file");
}

TEST_F(CliHardening, AValueJustOutsideItsBoundsIsShownExactly) {
  expectOneLineError(detect({"--skeleton", kSkeleton.string(), "--set", "vote.threshold=1.0000001", "--out", out()}), 2,
                     "value 1.0000001 is outside [0, 1]");
  // An integer too large for any count is out of the range too, not "not an integer".
  expectOneLineError(
      detect({"--skeleton", kSkeleton.string(), "--set", "sampling.count=99999999999999999999", "--out", out()}), 2,
      "value '99999999999999999999' is outside [2, 1e+07]");
}

TEST_F(CliHardening, OutputFormatsAndBoundsAreCheckedBeforeAnyWork) {
  const RunResult skeletonize = runSymskelIn(
      {}, {"skeletonize", "--cloud", kElephant.string(), "--out", (m_scratch / "s.tgf").string()}, m_scratch, kHang);
  expectOneLineError(skeletonize, 2, "s.tgf: unknown skeleton extension '.tgf' for writing");
  EXPECT_THAT(skeletonize.err, Not(HasSubstr("contraction"))) << "the extraction ran before the check";
  const RunResult sweep =
      runSymskelIn({}, {"sweep", "--shapes", "synthetic", "--views", "1000000", "--out", (m_scratch / "sw").string()},
                   m_scratch, kHang);
  expectOneLineError(sweep, 2, "--views expects a whole number from 1 to 64");
  EXPECT_FALSE(fs::exists(m_scratch / "sw"));
}

TEST_F(CliHardening, AReadOnlyOutputIsRefusedBeforeAnyWork) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write anything; run as another user to check this";
  const fs::path folder = m_scratch / "ro";
  fs::create_directory(folder);
  fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec);
  expectOneLineError(detect({"--skeleton", kSkeleton.string(), "--out", (folder / "r.json").string()}), 1,
                     "is not writable");
  fs::permissions(folder, fs::perms::owner_all);
  const fs::path file = m_scratch / "kept.json";
  writeText(file, "mine");
  fs::permissions(file, fs::perms::owner_read);
  expectOneLineError(detect({"--skeleton", kSkeleton.string(), "--out", file.string()}), 1, "read-only");
  EXPECT_EQ(readText(file), "mine");
}

// An immutable output (chattr +i) passes access() even for root, and replacing it fails: it is named before any
// work, not after it (skipped where the file system or the user cannot set the flag).
TEST_F(CliHardening, AnImmutableOutputIsRefusedBeforeAnyWork) {
  const fs::path file = m_scratch / "frozen.json";
  writeText(file, "mine");
  if (std::system(("chattr +i '" + file.string() + "' 2>/dev/null").c_str()) != 0) {
    GTEST_SKIP() << "chattr +i is not available here";
  }
  const RunResult run = detect({"--skeleton", kSkeleton.string(), "--out", file.string()});
  (void)std::system(("chattr -i '" + file.string() + "'").c_str());
  expectOneLineError(run, 1, "the file is immutable or append-only");
  EXPECT_THAT(run.err, Not(HasSubstr("symskel: sampling")));
  EXPECT_EQ(readText(file), "mine");
}

TEST_F(CliHardening, AFolderThatRefusesNewFilesIsNamedBeforeAnyWork) {
  // /proc passes access(W_OK) for root and refuses every new file: before, the run did all its work first.
  if (!fs::is_directory("/proc/self")) GTEST_SKIP() << "no /proc here";
  for (const std::string target : {"/proc/symskel-test.json", "/proc/self/status"}) {
    const RunResult run =
        runSymskelIn({}, {"detect", "--cloud", kCloud.string(), "--skeleton", kSkeleton.string(), "--out", target},
                     m_scratch, kHang);
    // As root: "no file can be created in the folder /proc"; as another user access() already refuses.
    expectOneLineError(run, 1, "cannot write /proc/");
    EXPECT_THAT(run.err, Not(HasSubstr("symskel: sampling"))) << target;  // no stage started
  }
}

// The tables bench writes beside --csv are checked with it, before any work; --repeat is bounded; sweep's --out that
// is not a folder is a usage error, as every other output of the wrong kind.
TEST_F(CliHardening, EveryOutputOfBenchAndSweepIsCheckedBeforeAnyWork) {
  ASSERT_EQ(mkfifo((m_scratch / "q-dense.csv").c_str(), 0600), 0);
  const RunResult dense = runSymskelIn(
      {}, {"bench", "--quick", "--run", "detect,dense", "--csv", (m_scratch / "q.csv").string()}, m_scratch, kHang);
  expectOneLineError(dense, 2, "q-dense.csv: is a FIFO");
  EXPECT_FALSE(fs::exists(m_scratch / "q.csv"));
  const RunResult repeat = runSymskelIn({}, {"bench", "--quick", "--repeat", "100000000"}, m_scratch, kHang);
  expectOneLineError(repeat, 2, "--repeat: 100000000 runs of each measurement, at most 1000");
  const RunResult sweep =
      runSymskelIn({}, {"sweep", "--quick", "--out", (m_scratch / "q-dense.csv").string()}, m_scratch, kHang);
  expectOneLineError(sweep, 2, "a file of that name exists, expected a folder");
}

// ---- 5. the memory limit ------------------------------------------------------------------------------------

TEST_F(CliHardening, TheMemoryLimitCountsTheCloudAndTheSamples) {
  const fs::path cloud = largeCloud(m_scratch.path(), 200000);
  const RunResult run =
      runSymskelIn("export SYMSKEL_MEMORY_LIMIT=128M",
                   {"detect", "--cloud", cloud.string(), "--skeleton", (samplesDir() / "elephant.tgf").string(),
                    "--set", "sampling.count=10000000", "--out", out(), "--quiet"},
                   m_scratch, kHang);
  expectOneLineError(run, 2, "sampling.count: 200000 samples: the detection needs about");
  EXPECT_THAT(run.err, HasSubstr("128 MB available"));
  EXPECT_FALSE(fs::exists(m_scratch / "r.json"));
}

// ---- found by a hostile review of the above -------------------------------------------------------------------

TEST_F(CliHardening, AJointsJsonWithAByteOrderMarkIsRead) {
  std::string joints = "\xEF\xBB\xBF{\"joints\": [";
  for (int i = 0; i < 20; ++i) {
    joints += (i ? ", [" : "[") + std::to_string(i) + ", " + std::to_string(i % 3) + ", " + std::to_string(i % 5) + "]";
  }
  joints += "]}";
  const fs::path skeleton = m_scratch / "bom.joints.json";
  writeText(skeleton, joints);
  const RunResult run = detect({"--skeleton", skeleton.string(), "--any-skeleton", "--out", out()}, {}, kElephant);
  EXPECT_NE(run.exitCode, 124) << "hung";
  EXPECT_TRUE(run.exitCode == 0 || run.exitCode == 3) << run.err;
}

TEST_F(CliHardening, ResultRegionIdsOutOfRangeAreRefused) {
  ASSERT_EQ(detect({"--skeleton", kSkeleton.string(), "--out", out()}).exitCode, 0);
  nlohmann::json root = nlohmann::json::parse(readText(m_scratch / "r.json"));
  ASSERT_FALSE(root["regions"].empty());
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, long long>>{{"id", 1000000000}, {"partner", 4294967296LL}, {"id", -1}}) {
    nlohmann::json bad = root;
    bad["regions"][0][key] = value;
    writeText(m_scratch / "bad.json", bad.dump());
    const RunResult eval = runSymskelIn(
        {}, {"eval", "--cloud", kCloud.string(), "--result", (m_scratch / "bad.json").string(), "--truth", "none.txt"},
        m_scratch, kHang);
    expectOneLineError(eval, 3, "bad.json: key '" + key + "': expected a whole number from 0 to ");
  }
}

TEST_F(CliHardening, OneOutputNamedTwoWaysIsRefusedBeforeAnyWork) {
  fs::create_directories(m_scratch / "x");
  const std::string folder = m_scratch.path().string();
  for (const std::string& labels : {folder + "/./s.ply", folder + "/x/../s.ply", folder + "//s.ply"}) {
    const RunResult run = detect({"--skeleton", kSkeleton.string(), "--out", folder + "/s.ply", "--labels", labels});
    expectOneLineError(run, 2, "--out and --labels name the same file");
  }
  EXPECT_FALSE(fs::exists(m_scratch / "s.ply"));
}

TEST_F(CliHardening, NamesThatAreNotUtf8AreWrittenIntoTheResult) {
  const fs::path cloud = m_scratch / "caf\xe9.off";
  fs::copy_file(kCloud, cloud);
  const RunResult run = detect({"--skeleton", kSkeleton.string(), "--out", out()}, {}, cloud);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NO_THROW({
    const nlohmann::json parsed = nlohmann::json::parse(readText(m_scratch / "r.json"));
    EXPECT_TRUE(parsed.is_object());
  });
}

TEST_F(CliHardening, ACloudAtOnePointIsNamedNotItsSkeleton) {
  std::string text;
  for (int i = 0; i < 30; ++i) text += "0 0 0\n";
  const fs::path cloud = m_scratch / "z.xyz";
  writeText(cloud, text);
  expectOneLineError(detect({"--skeleton", kSkeleton.string(), "--out", out()}, {}, cloud), 3,
                     "z.xyz: all points coincide");
}

TEST_F(CliHardening, AnEmptyOrBinaryParameterFileIsExit2) {
  const fs::path params = m_scratch / "p.json";
  for (const std::string& text : {std::string(), std::string("{\"a\"\0: 1}", 9)}) {
    writeText(params, text);
    expectOneLineError(detect({"--skeleton", kSkeleton.string(), "--params", params.string(), "--out", out()}), 2,
                       "p.json: ");
  }
}

TEST_F(CliHardening, AnOutputNameNearTheLengthLimitIsWritten) {
  const fs::path result = m_scratch / (std::string(250, 'a') + ".json");
  const RunResult run = detect({"--skeleton", kSkeleton.string(), "--out", result.string()});
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(fs::exists(result));
}

TEST_F(CliHardening, TheDenseReferenceIsBoundedBeforeAnyWork) {
  expectOneLineError(detect({"--skeleton", (samplesDir() / "elephant.tgf").string(), "--set", "spectral.dense=true",
                             "--set", "sampling.count=100000", "--out", out()},
                            {}, kElephant),
                     2, "samples with the dense reference (scm.dense, spectral.dense): at most 4000");
}

TEST_F(CliHardening, ABinaryFileAsATruthIsNamedSo) {
  ASSERT_EQ(detect({"--skeleton", kSkeleton.string(), "--out", out()}).exitCode, 0);
  const fs::path truth = m_scratch / "nul.txt";
  writeText(truth, std::string(100, '\0'));
  const RunResult eval = runSymskelIn(
      {}, {"eval", "--cloud", kCloud.string(), "--result", out(), "--truth", truth.string()}, m_scratch, kHang);
  expectOneLineError(eval, 3, "nul.txt: byte 0: a NUL byte: expected a text file");
}

TEST_F(CliHardening, ADashIsStandardOutputAndTheSummaryMovesToStderr) {
  // Before, `--out -` wrote a file named "-" into the working folder.
  const std::string setup = "cd " + m_scratch.path().string();
  const RunResult run = runSymskelIn(
      setup, {"detect", "--cloud", kCloud.string(), "--skeleton", kSkeleton.string(), "--out", "-"}, m_scratch, kHang);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json result = nlohmann::json::parse(run.out);
  EXPECT_TRUE(result.contains("regions"));
  EXPECT_THAT(run.err, HasSubstr("wrote        -"));
  EXPECT_FALSE(fs::exists(m_scratch / "-"));
  // One standard output a run.
  const RunResult both = runSymskelIn(
      setup, {"detect", "--cloud", kCloud.string(), "--skeleton", kSkeleton.string(), "--out", "-", "--labels", "-"},
      m_scratch, kHang);
  expectOneLineError(both, 2, "--out and --labels name the same file");
  // complete's report is JSON too.
  const RunResult report = runSymskelIn(setup,
                                        {"complete", "--cloud", kCloud.string(), "--skeleton", kSkeleton.string(),
                                         "--hole", "sphere:-0.26,1.47,0.3,0.05", "--out", "c.ply", "--report", "-"},
                                        m_scratch, kHang);
  ASSERT_EQ(report.exitCode, 0) << report.err;
  EXPECT_TRUE(nlohmann::json::parse(report.out).contains("holes"));
  EXPECT_THAT(report.err, HasSubstr("wrote        c.ply"));
  // A file named "-" is ./-.
  const RunResult file = runSymskelIn(
      setup, {"detect", "--cloud", kCloud.string(), "--skeleton", kSkeleton.string(), "--out", "./-", "--quiet"},
      m_scratch, kHang);
  EXPECT_EQ(file.exitCode, 0) << file.err;
  EXPECT_TRUE(file.out.empty());
  EXPECT_TRUE(fs::is_regular_file(m_scratch / "-"));
}

TEST_F(CliHardening, AClosedPipeOnStandardOutputIsAnErrorNotASilentSignal) {
  // `symskel params | head -1`: the reader is gone before the table is written. Every write then fails (EPIPE).
  int pipeEnds[2];
  ASSERT_EQ(::pipe(pipeEnds), 0);
  ::close(pipeEnds[0]);
  const fs::path errPath = m_scratch / "err.txt";
  std::vector<std::string> words = {SYMSKEL_CLI_PATH, "params"};
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipeEnds[1], 1);
  posix_spawn_file_actions_addopen(&actions, 2, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, SYMSKEL_CLI_PATH, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipeEnds[1]);
  ASSERT_EQ(failed, 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  RunResult run;
  run.exitCode = WEXITSTATUS(status);
  run.err = readText(errPath);
  expectOneLineError(run, 1, "writing to standard output failed");
}

}  // namespace
}  // namespace symskel::cli::test
