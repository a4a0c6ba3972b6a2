#include "fuzz_readers.h"

#include "symskel/core/error.h"
#include "symskel/core/params.h"
#include "symskel/io/cloud_io.h"
#include "symskel/io/completed_cloud.h"
#include "symskel/io/parsing.h"
#include "symskel/io/result_io.h"
#include "symskel/io/skeleton_io.h"
#include "symskel/io/symmetry_truth.h"

#include <optional>

namespace symskel::fuzz {
namespace {

using Parse = std::function<void(std::string_view, const std::string&)>;

/// Longer messages are not "a clear one-line error": they quote the input instead of pointing into it.
constexpr std::size_t kMaxMessage = 1000;

const Parse cloud = [](std::string_view bytes, const std::string& file) {
  static_cast<void>(io::parsePointCloud(bytes, file));
};
// Meshes are also read by sampling their faces (symskel detect --sample-mesh, the studio's mesh option).
const Parse sampledMesh = [](std::string_view bytes, const std::string& file) {
  static_cast<void>(io::parsePointCloud(bytes, file, {.meshMode = io::MeshMode::Sample, .meshSamples = 64}));
};
const Parse skeleton = [](std::string_view bytes, const std::string& file) {
  static_cast<void>(io::parseSkeleton(bytes, file));
};
const Parse flags = [](std::string_view bytes, const std::string& file) {
  static_cast<void>(io::parseSynthesizedFlags(bytes, file));
};

/// A parse of a counted input (splitCountLine); an input without its count line is left alone.
Parse counted(std::function<void(const CountedInput&, const std::string&)> parse) {
  return [parse = std::move(parse)](std::string_view bytes, const std::string& file) {
    CountedInput input;
    if (!splitCountLine(bytes, input)) throw InputError(file + ": the fuzz input lacks its count line 'N [M]'");
    parse(input, file);
  };
}

/// The ground-truth input is a partner list, or two vertex lists separated by a line `---` (X.vts, X.sym.vts).
void parseTruth(const CountedInput& input, const std::string& file) {
  constexpr std::string_view kSeparator = "\n---\n";
  const auto points = static_cast<std::size_t>(input.points);
  const std::size_t separator = input.file.find(kSeparator);
  if (separator == std::string_view::npos) {
    static_cast<void>(io::parsePartnerList(input.file, file, points));
    return;
  }
  static_cast<void>(io::parseVertexListPair(input.file.substr(0, separator), "fuzz.vts",
                                            input.file.substr(separator + kSeparator.size()), "fuzz.sym.vts", points));
}

std::vector<FuzzReader> makeReaders() {
  return {
      {"ply", "fuzz.ply", {cloud, sampledMesh, skeleton, flags}},
      {"xyz", "fuzz.xyz", {cloud, flags}},
      {"pcd", "fuzz.pcd", {cloud, flags}},
      {"off", "fuzz.off", {cloud, sampledMesh}},
      {"obj", "fuzz.obj", {cloud, sampledMesh, skeleton}},
      {"stl", "fuzz.stl", {cloud, sampledMesh}},
      {"cg", "fuzz.cg", {skeleton}},
      {"polylines", "fuzz.polylines.txt", {skeleton}},
      {"swc", "fuzz.swc", {skeleton}},
      {"tgf", "fuzz.tgf", {skeleton}},
      {"parent_list", "fuzz.skeleton", {skeleton}},
      {"joints_csv", "fuzz.joints.csv", {skeleton}},
      {"joints_json", "fuzz.joints.json", {skeleton}},
      {"params", "fuzz.params.json", {[](std::string_view bytes, const std::string& file) {
         static_cast<void>(io::parseParamsJson(bytes, file, core::Params{}));
       }}},
      {"result", "fuzz.result.json", {[](std::string_view bytes, const std::string& file) {
         static_cast<void>(io::parseResultJson(bytes, file));
       }}},
      {"surface_map", "fuzz.map.txt", {counted([](const CountedInput& input, const std::string& file) {
         static_cast<void>(io::parseSurfaceMap(input.file, file, static_cast<std::size_t>(input.points),
                                               static_cast<int>(input.nodes)));
       })}},
      {"truth", "fuzz.truth.txt", {counted(parseTruth)}},
  };
}

void checkMessage(const std::string& message) {
  const auto fail = [&](const std::string& what) {
    throw BadMessage(what + ": " + message.substr(0, kMaxMessage) + (message.size() > kMaxMessage ? "..." : ""));
  };
  if (message.rfind("fuzz.", 0) != 0) fail("the message does not start with the file name");
  if (message.find_first_of("\n\r") != std::string::npos) fail("the message has more than one line");
  if (message.size() > kMaxMessage) fail("the message is longer than " + std::to_string(kMaxMessage) + " bytes");
}

}  // namespace

const std::vector<FuzzReader>& ioReaders() {
  static const std::vector<FuzzReader> readers = makeReaders();
  return readers;
}

const FuzzReader* findIoReader(std::string_view name) {
  for (const FuzzReader& reader : ioReaders()) {
    if (reader.name == name) return &reader;
  }
  return nullptr;
}

FuzzOutcome runReader(const FuzzReader& reader, std::string_view bytes) {
  FuzzOutcome outcome;
  for (std::size_t p = 0; p < reader.parses.size(); ++p) {
    try {
      reader.parses[p](bytes, reader.file);
      if (p == 0) outcome.accepted = true;
    } catch (const Error& error) {
      checkMessage(error.what());
      outcome.errors.emplace_back(error.what());
    }
  }
  return outcome;
}

bool splitCountLine(std::string_view bytes, CountedInput& input) {
  const std::size_t newline = bytes.find('\n');
  if (newline == std::string_view::npos) return false;
  io::parsing::LineReader reader(bytes.substr(0, newline), "count line");
  if (!reader.next() || reader.size() > 2) return false;
  const std::optional<long long> points = io::parsing::toInteger(reader.token(0));
  const std::optional<long long> nodes = reader.size() == 2 ? io::parsing::toInteger(reader.token(1)) : 0;
  if (!points || !nodes || *points < 0 || *points > kMaxCount || *nodes < 0 || *nodes > kMaxCount) return false;
  input = {*points, *nodes, bytes.substr(newline + 1)};
  return true;
}

}  // namespace symskel::fuzz
