#include "symskel/io/result_io.h"

#include "symskel/core/error.h"
#include "symskel/io/output.h"
#include "symskel/io/parsing.h"

#include "json_support.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <variant>
#include <vector>

namespace symskel::io {

namespace {

using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;  // keeps the documented key order in written files

Json parseJson(std::string_view text, const std::string& file) {
  if (text.empty()) parsing::fail(file, "the file is empty");
  if (const auto deep = json_support::tooDeepAt(text)) parsing::failAtByte(file, *deep, json_support::tooDeepMessage());
  Json parsed;
  try {
    parsed = Json::parse(text);
  } catch (const Json::parse_error& e) {
    parsing::failAtByte(file, e.byte, parsing::jsonErrorText(e.what()));
  } catch (const Json::exception& e) {  // e.g. a number beyond the range of a double
    parsing::fail(file, parsing::jsonErrorText(e.what()));
  }
  if (const auto twice = json_support::duplicateKeyAt(text)) {
    parsing::failAtLine(file, json_support::lineAt(text, twice->second),
                        "key " + parsing::excerpt(twice->key) + " is given twice in one object (first on line " +
                            std::to_string(json_support::lineAt(text, twice->first)) + "); give each key once");
  }
  return parsed;
}

OrderedJson valueJson(const core::ParamValue& value) {
  return std::visit([](const auto& v) { return OrderedJson(v); }, value);
}

const char* typeName(core::ParamType type) {
  switch (type) {
    case core::ParamType::Bool:
      return "bool";
    case core::ParamType::Int:
      return "int";
    case core::ParamType::Double:
      return "double";
    case core::ParamType::Choice:
      return "choice";
  }
  return "";
}

/// "name": value for every parameter, in table order.
OrderedJson paramsJson(const core::Params& params) {
  OrderedJson object = OrderedJson::object();
  for (const core::ParamInfo& info : core::parameterTable()) object[info.name] = valueJson(info.get(params));
  return object;
}

/// `value` for a message: as JSON (control characters escaped), cut after a few dozen characters.
std::string shown(const Json& value) { return json_support::excerpt(value); }

[[noreturn]] void wrongType(const core::ParamInfo& info, const Json& value, const std::string& file,
                            const char* expected) {
  throw ParameterError(file + ": parameter '" + info.name + "': expected " + expected + ", found " + shown(value));
}

/// `act()`, with the file put before the message of a ParameterError from core (which knows no files).
template <class Act>
auto withFile(const std::string& file, Act act) {
  try {
    return act();
  } catch (const ParameterError& error) {
    throw ParameterError(file + ": " + error.what());
  }
}

/// `value` as the type `info` declares; ParameterError naming the file and parameter otherwise.
core::ParamValue paramValue(const core::ParamInfo& info, const Json& value, const std::string& file) {
  switch (info.type) {
    case core::ParamType::Bool:
      if (!value.is_boolean()) wrongType(info, value, file, "true or false");
      return value.get<bool>();
    case core::ParamType::Int:
      if (value.is_number_unsigned()) {
        if (value.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<long long>::max())) {
          wrongType(info, value, file, "an integer");
        }
        return static_cast<long long>(value.get<std::uint64_t>());
      }
      if (value.is_number_integer()) return value.get<long long>();
      if (value.is_number_float()) {
        const double v = value.get<double>();
        if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 9e18) return static_cast<long long>(v);
      }
      wrongType(info, value, file, "an integer");
    case core::ParamType::Double:
      if (!value.is_number()) wrongType(info, value, file, "a number");
      return value.get<double>();
    case core::ParamType::Choice:
      if (!value.is_string()) wrongType(info, value, file, "a string (one of the choices)");
      return value.get<std::string>();
  }
  wrongType(info, value, file, "a value");
}

/// Applies every "dotted.name": value, or nested {"section": {"name": value}}, of `root` to `params`, in file
/// order (depth first). A stack instead of recursion: the depth of the input decides nothing about the stack.
void applyParams(const Json& root, core::Params& params, const std::string& file) {
  struct Level {
    const Json* object;
    Json::const_iterator next;
    std::string prefix;
  };
  std::vector<Level> stack;
  stack.push_back({&root, root.begin(), ""});
  std::set<std::string> applied;  // a name given both dotted and nested would otherwise be set twice, silently
  while (!stack.empty()) {
    Level& level = stack.back();
    if (level.next == level.object->end()) {
      stack.pop_back();
      continue;
    }
    const std::string key = level.next.key();
    const Json& value = *level.next;
    ++level.next;
    if (stack.size() == 1 && key == "preset") continue;
    const std::string name = level.prefix + key;
    if (value.is_object()) {
      stack.push_back({&value, value.begin(), name + "."});  // `level` is not used after this
      continue;
    }
    const core::ParamInfo info = withFile(file, [&] { return core::findParameter(name); });
    if (!applied.insert(info.name).second) {
      throw ParameterError(file + ": parameter " + parsing::excerpt(info.name) +
                           " is given twice (once dotted, once nested in its section); give it once");
    }
    const core::ParamValue parsed = paramValue(info, value, file);
    withFile(file, [&] { core::setParameter(params, info, parsed); });
  }
}

core::Params paramsFromJson(const Json& root, core::Params params, const std::string& file) {
  if (!root.is_object()) {
    parsing::fail(file, std::string("expected a JSON object of parameters, found ") + root.type_name());
  }
  if (const auto preset = root.find("preset"); preset != root.end()) {
    if (!preset->is_string())
      parsing::fail(file, "expected \"preset\": \"default\" or \"paper\", found " + shown(*preset));
    params = withFile(file, [&] { return core::presetParams(preset->get<std::string>()); });
  }
  applyParams(root, params, file);
  return params;
}

/// Reads keys of a result file with messages naming the file and the key.
class ResultReader {
 public:
  explicit ResultReader(std::string file) : m_file(std::move(file)) {}

  const Json& member(const Json& object, const std::string& key) const {
    if (!object.is_object()) parsing::fail(m_file, "expected a JSON object around key '" + key + "'");
    const auto it = object.find(key);
    if (it == object.end()) parsing::fail(m_file, "missing key '" + key + "'");
    return *it;
  }

  template <class T>
  T get(const Json& object, const std::string& key) const {
    const Json& value = member(object, key);
    try {
      return value.get<T>();
    } catch (const Json::exception& e) {
      parsing::fail(m_file, "key '" + key + "': " + parsing::jsonErrorText(e.what()));
    }
  }

  /// A whole number in [lo, hi]; nlohmann's get<int> would wrap 2^32 to 0 silently.
  [[nodiscard]] long long whole(const Json& object, const std::string& key, long long lo, long long hi) const {
    const Json& value = member(object, key);
    if (!value.is_number_integer()) {
      parsing::fail(m_file, "key '" + key + "': expected a whole number, found " + parsing::excerpt(value.dump()));
    }
    const bool negative = value.is_number_integer() && !value.is_number_unsigned() && value.get<long long>() < 0;
    const long long number = negative ? value.get<long long>()
                                      : static_cast<long long>(std::min<unsigned long long>(
                                            value.get<unsigned long long>(), static_cast<unsigned long long>(hi) + 1));
    if (number < lo || number > hi) {
      parsing::fail(m_file, "key '" + key + "': expected a whole number from " + std::to_string(lo) + " to " +
                                std::to_string(hi) + ", found " + parsing::excerpt(value.dump()));
    }
    return number;
  }

  [[nodiscard]] const std::string& file() const { return m_file; }

 private:
  std::string m_file;
};

}  // namespace

std::string formatResultJson(const core::DetectionResult& result, const ResultSource& source,
                             const core::SkeletonChoice* choice) {
  const auto array = [] { return OrderedJson::array(); };
  OrderedJson root;
  root["format"] = "symskel-result";
  root["version"] = 1;
  root["source"] = {{"cloud", source.cloudPath},
                    {"skeleton", source.skeletonPath},
                    {"surface_map", source.surfaceMapPath.empty() ? OrderedJson() : OrderedJson(source.surfaceMapPath)},
                    {"points", source.pointCount}};
  if (!source.labelsPath.empty()) root["outputs"] = {{"labels", source.labelsPath}, {"run", source.run}};
  root["params"] = paramsJson(result.params);

  OrderedJson nodes = array();
  OrderedJson edges = array();
  if (result.skeleton) {
    for (const core::Vec3& p : result.skeleton->refined.skeleton.nodes) nodes.push_back({p.x(), p.y(), p.z()});
    for (const auto& [a, b] : result.skeleton->refined.skeleton.edges) edges.push_back({a, b});
  }
  root["skeleton"] = {{"nodes", std::move(nodes)}, {"edges", std::move(edges)}};

  OrderedJson pairs = array();
  if (result.votes) {
    for (const core::VotedPair& p : result.votes->symmetricPairs) pairs.push_back({p.pair.a, p.pair.b, p.votes});
  }
  root["symmetric_node_pairs"] = std::move(pairs);
  root["axis_nodes"] = result.votes ? OrderedJson(result.votes->axisNodes) : array();

  const std::vector<int> noSamples;
  const std::vector<int>& samples = result.sampling ? result.sampling->samples : noSamples;
  root["samples"] = samples;
  root["sample_nodes"] = result.sampling ? OrderedJson(result.sampling->sampleNode) : array();
  // The orbits (the spectral clusters after merging, core/regions.h); the spectral analysis's own labels beside.
  root["clusters"] = result.regions    ? OrderedJson(result.regions->clusterOfSample)
                     : result.spectral ? OrderedJson(result.spectral->labels)
                                       : array();
  root["spectral_clusters"] = result.spectral ? OrderedJson(result.spectral->labels) : array();

  const auto inputIndex = [&](int sample) {
    return sample >= 0 && static_cast<std::size_t>(sample) < samples.size() ? samples[sample] : -1;
  };
  OrderedJson regions = array();
  if (result.regions) {
    for (const core::Region& region : result.regions->regions) {
      OrderedJson members = array();
      for (const int s : region.samples) members.push_back(inputIndex(s));
      regions.push_back(
          {{"id", region.id},
           {"kind", region.kind == core::RegionKind::Self ? "self" : "pair"},
           {"partner", region.partner < 0 ? OrderedJson() : OrderedJson(region.partner)},
           {"cluster", region.cluster},
           {"confidence", result.confidence ? OrderedJson(core::groupScore(*result.confidence, region.samples,
                                                                           result.params.confidence))
                                            : OrderedJson()},
           {"samples", std::move(members)}});
    }
  }
  root["regions"] = std::move(regions);

  OrderedJson pointPairs = array();
  if (result.pointMap) {
    const std::vector<int>& partner = result.pointMap->partnerPoint;
    for (std::size_t s = 0; s < partner.size() && s < samples.size(); ++s) {
      if (partner[s] >= 0) pointPairs.push_back({samples[s], partner[s]});
    }
  }
  root["point_pairs"] = std::move(pointPairs);

  if (result.confidence) {
    const core::MapConfidence& c = *result.confidence;
    root["confidence"] = {{"estimated_rate", c.score},
                          {"poor", c.poor},
                          {"warn_below", result.params.confidence.warnBelow},
                          {"distortion", c.distortion},
                          {"involution", c.involution},
                          {"mapped_share", c.mappedShare}};
  } else {
    root["confidence"] = OrderedJson();
  }

  if (choice != nullptr && !choice->candidates.empty()) {
    OrderedJson candidates = array();
    for (const core::SkeletonCandidate& c : choice->candidates) {
      candidates.push_back({{"method", c.method},
                            {"seed", c.seed},
                            {"nodes", c.nodes},
                            {"terminals", c.terminals},
                            {"junctions", c.junctions},
                            {"confidence", c.confidence},
                            {"agreement", c.agreement},
                            {"error", c.error.empty() ? OrderedJson() : OrderedJson(c.error)}});
    }
    root["skeleton_choice"] = {
        {"rule", choice->rule == core::SkeletonChoiceRule::Confidence ? "confidence" : "agreement"},
        {"kept", choice->chosen},
        {"candidates", std::move(candidates)}};
  } else {
    root["skeleton_choice"] = OrderedJson();
  }

  const core::DetectionStats& st = result.stats;
  root["stats"] = {
      {"nodes", st.nodes},
      {"samples", st.samples},
      {"terminals", st.terminals},
      {"junctions", st.junctions},
      {"branches", st.branches},
      {"candidate_pairs", st.candidatePairs},
      {"after_similarity", st.afterSimilarity},
      {"after_branch", st.afterBranch},
      {"after_profile", st.afterProfile},
      {"after_support", st.afterSupport},
      {"elector_pairs", st.electorPairs},
      {"symmetric_pairs", st.symmetricPairs},
      {"axis_nodes", st.axisNodes},
      {"scm_non_zeros", st.scmNonZeros},
      {"scm_covered_samples", st.scmCoveredSamples},
      {"scm_samples", st.scmSamples},
      {"cluster_count", st.clusterCount},
      {"spectral_cluster_count", st.spectralClusters},
      {"regions", st.regions},
      {"mapped_samples", st.mappedSamples},
      {"eigenvalues", result.spectral ? OrderedJson(result.spectral->eigenvalues) : array()},
      {"count_scores", result.spectral ? OrderedJson(result.spectral->countScores) : array()},
      {"affinity_eigenvalues", result.spectral ? OrderedJson(result.spectral->affinityEigenvalues) : array()},
  };
  const core::StageTimings& t = result.timings;
  root["timings_ms"] = {
      {"preprocess", t.preprocess}, {"electors", t.electors}, {"vote", t.vote},       {"scm", t.scm},
      {"point_map", t.pointMap},    {"spectral", t.spectral}, {"regions", t.regions}, {"total", t.total}};

  return root.dump(1, ' ', false, Json::error_handler_t::replace) + '\n';
}

void writeResultJson(const std::filesystem::path& path, const core::DetectionResult& result, const ResultSource& source,
                     const std::vector<std::filesystem::path>& protectedInputs, const core::SkeletonChoice* choice,
                     OutputGroup* group) {
  const std::string text = formatResultJson(result, source, choice);
  writeFileAtomically(
      path, [&](std::ostream& out) { out << text; }, protectedInputs, group);
}

StoredResult readResultJson(const std::filesystem::path& path) {
  parsing::ReadLimits limits;
  limits.maxBytes = parsing::kMaxResultFileBytes;
  limits.kind = "result";
  limits.text = true;
  return parseResultJson(parsing::readWholeFile(path, limits), path.string());
}

StoredResult parseResultJson(std::string_view text, const std::string& name) {
  const ResultReader in(name);
  const Json root = parseJson(text, name);
  if (!root.is_object()) parsing::fail(in.file(), std::string("expected a JSON object, found ") + root.type_name());
  const Json& format = in.member(root, "format");
  if (format != "symskel-result") {
    parsing::fail(in.file(), "expected \"format\": \"symskel-result\", found " + shown(format));
  }
  const Json& version = in.member(root, "version");
  if (version != 1) parsing::fail(in.file(), "unsupported version " + shown(version) + " (this build reads version 1)");

  StoredResult result;
  const Json& source = in.member(root, "source");
  result.source.cloudPath = in.get<std::string>(source, "cloud");
  result.source.skeletonPath = in.get<std::string>(source, "skeleton");
  const Json& surfaceMap = in.member(source, "surface_map");
  result.source.surfaceMapPath = surfaceMap.is_null() ? "" : in.get<std::string>(source, "surface_map");
  result.source.pointCount = in.get<std::size_t>(source, "points");
  result.params = paramsFromJson(in.member(root, "params"), core::Params{}, in.file());
  const Json& skeleton = in.member(root, "skeleton");
  for (const auto& p : in.get<std::vector<std::array<double, 3>>>(skeleton, "nodes")) {
    result.skeleton.nodes.emplace_back(p[0], p[1], p[2]);
  }
  result.skeleton.edges = in.get<std::vector<std::pair<int, int>>>(skeleton, "edges");
  for (const auto& [a, b] : result.skeleton.edges) {
    if (a < 0 || b < 0 || a >= result.skeleton.nodeCount() || b >= result.skeleton.nodeCount()) {
      parsing::fail(in.file(), "key 'skeleton.edges': edge {" + std::to_string(a) + ", " + std::to_string(b) +
                                   "} is out of range for " + std::to_string(result.skeleton.nodeCount()) + " nodes");
    }
  }
  result.symmetricNodePairs = in.get<std::vector<std::array<double, 3>>>(root, "symmetric_node_pairs");
  result.axisNodes = in.get<std::vector<int>>(root, "axis_nodes");
  result.samples = in.get<std::vector<int>>(root, "samples");
  result.sampleNodes = in.get<std::vector<int>>(root, "sample_nodes");
  result.clusters = in.get<std::vector<int>>(root, "clusters");
  const Json& regions = in.member(root, "regions");
  if (!regions.is_array()) parsing::fail(in.file(), "key 'regions': expected an array");
  // Ids index the regions (the writer numbers them in order), partners too: an id of 10^9 must not make a
  // reader allocate for it.
  const auto regionCount = static_cast<long long>(regions.size());
  for (const Json& r : regions) {
    core::Region region;
    region.id = static_cast<int>(in.whole(r, "id", 0, std::max(regionCount - 1, 0LL)));
    const std::string kind = in.get<std::string>(r, "kind");
    if (kind != "self" && kind != "pair") {
      parsing::fail(in.file(), "key 'regions.kind': expected \"self\" or \"pair\", found \"" + kind + "\"");
    }
    region.kind = kind == "self" ? core::RegionKind::Self : core::RegionKind::Pair;
    const Json& partner = in.member(r, "partner");
    region.partner = partner.is_null() ? -1 : static_cast<int>(in.whole(r, "partner", 0, regionCount - 1));
    region.cluster = static_cast<int>(in.whole(r, "cluster", -1, std::max<long long>(result.samples.size(), 1)));
    region.samples = in.get<std::vector<int>>(r, "samples");
    result.regions.push_back(std::move(region));
  }
  result.pointPairs = in.get<std::vector<std::pair<int, int>>>(root, "point_pairs");
  return result;
}

core::Params readParamsJson(const std::filesystem::path& path, const core::Params& base) {
  parsing::ReadLimits limits;
  limits.maxBytes = parsing::kMaxParamsFileBytes;
  limits.kind = "parameter";
  limits.text = true;
  std::string text;
  try {
    text = parsing::readWholeFile(path, limits);
  } catch (const InputError& e) {
    // A regular file that is empty, binary or too large is a bad parameter file (exit 2, as for its syntax); one
    // that is missing or not a regular file is unusable input.
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec)) throw ParameterError(e.what());
    throw;
  }
  return parseParamsJson(text, path.string(), base);
}

core::Params parseParamsJson(std::string_view text, const std::string& name, const core::Params& base) {
  // What a parameter file says is a parameter error (exit 2) whatever is wrong with it — syntax, nesting, a value
  // out of range or of the wrong type — so that one kind of mistake gets one exit code (issue 25, item 9); only a
  // file that cannot be read at all stays an input error.
  try {
    return paramsFromJson(parseJson(text, name), base, name);
  } catch (const InputError& e) {
    throw ParameterError(e.what());
  }
}

void writeParamsJson(const std::filesystem::path& path, const core::Params& params,
                     const std::vector<std::filesystem::path>& protectedInputs) {
  const OrderedJson object = paramsJson(params);
  writeFileAtomically(
      path, [&](std::ostream& out) { out << object.dump(2, ' ', false, Json::error_handler_t::replace) << '\n'; },
      protectedInputs);
}

std::string parameterTableJson(const core::Params& defaults) {
  OrderedJson parameters = OrderedJson::array();
  for (const core::ParamInfo& info : core::parameterTable()) {
    OrderedJson entry;
    entry["name"] = info.name;
    entry["type"] = typeName(info.type);
    entry["default"] = valueJson(info.get(defaults));
    entry["paper"] = info.paperValue;
    entry["unit"] = info.unit;
    entry["section"] = info.section;
    entry["description"] = info.description;
    if (info.type == core::ParamType::Choice) entry["choices"] = info.choices;
    entry["min"] = info.min;
    entry["max"] = info.max;
    parameters.push_back(std::move(entry));
  }
  return OrderedJson{{"parameters", std::move(parameters)}}.dump(2);
}

namespace {

/// A table cell: `|` escaped, so that a unit or description cannot split the row.
std::string cell(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::string markdownValue(const core::ParamValue& value) {
  if (const bool* flag = std::get_if<bool>(&value)) return *flag ? "on" : "off";
  std::string text = core::formatParameterValue(value);
  text.insert(text.begin(), '`');  // built in place (GCC 12 warns falsely on "`" + std::string)
  text += '`';
  return text;
}

std::string markdownRange(const core::ParamInfo& info) {
  switch (info.type) {
    case core::ParamType::Bool:
      return "on, off";
    case core::ParamType::Choice: {
      std::string out;
      for (const std::string& choice : info.choices) out += (out.empty() ? "" : ", ") + choice;
      return out;
    }
    case core::ParamType::Int:
      return core::formatParameterValue(static_cast<long long>(info.min)) + " … " +
             core::formatParameterValue(static_cast<long long>(info.max));
    case core::ParamType::Double:
      return core::formatParameterValue(info.min) + " … " + core::formatParameterValue(info.max);
  }
  return "";
}

}  // namespace

std::string parameterTableMarkdown(const core::Params& defaults, const core::Params& paper) {
  std::string out;
  std::string group;
  for (const core::ParamInfo& info : core::parameterTable()) {
    const std::string prefix = info.name.substr(0, info.name.find('.'));
    if (prefix != group) {
      group = prefix;
      if (!out.empty()) out += '\n';
      out += "#### `";
      out += group;
      out += ".*`\n\n";
      out += "| name | default | `--preset paper` | the paper says | unit | range | section | meaning |\n";
      out += "|---|---|---|---|---|---|---|---|\n";
    }
    const core::ParamValue ours = info.get(defaults);
    const core::ParamValue printed = info.get(paper);
    out += "| `" + cell(info.name) + "` | " + cell(markdownValue(ours)) + " | " +
           cell(ours == printed ? std::string("same") : markdownValue(printed)) + " | " + cell(info.paperValue) +
           " | " + cell(info.unit) + " | " + cell(markdownRange(info)) + " | " + cell(info.section) + " | " +
           cell(info.description) + " |\n";
  }
  return out;
}

}  // namespace symskel::io
