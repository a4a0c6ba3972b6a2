#include "symskel/io/symmetry_truth.h"

#include "symskel/core/error.h"
#include "symskel/io/parsing.h"

#include <algorithm>
#include <string_view>
#include <system_error>

namespace symskel::io {
namespace {

namespace fs = std::filesystem;

bool endsWith(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

/// The one integer on the reader's current line.
long long lineInteger(const parsing::LineReader& reader, std::string_view what) {
  if (reader.size() != 1) {
    reader.fail("expected one " + std::string(what) + " per line, found " + std::to_string(reader.size()) +
                " values: " + parsing::excerpt(reader.text()));
  }
  return reader.integer(0, what);
}

/// 0-based vertex indices of a 1-based .vts list, each checked against `pointCount`.
std::vector<int> parseVertexList(std::string_view text, const std::string& file, std::size_t pointCount) {
  if (text.empty()) parsing::fail(file, "the file is empty");
  parsing::LineReader reader(text, file);
  std::vector<int> vertices;
  while (reader.next()) {
    const long long id = lineInteger(reader, "1-based vertex id");
    if (id < 1 || static_cast<unsigned long long>(id) > pointCount) {
      reader.fail("vertex id " + std::to_string(id) + " is out of range: expected 1 to " + std::to_string(pointCount) +
                  " (1-based, the cloud has " + std::to_string(pointCount) + " points)");
    }
    vertices.push_back(static_cast<int>(id - 1));
  }
  return vertices;
}

void addPartner(std::vector<int>& partners, int partner) {
  if (std::find(partners.begin(), partners.end(), partner) == partners.end()) partners.push_back(partner);
}

SymmetryTruth readVertexPair(const fs::path& path, const fs::path& partnerPath, std::size_t pointCount) {
  std::error_code error;
  if (!fs::exists(partnerPath, error)) {
    parsing::fail(path.string(), "its partner list " + partnerPath.string() +
                                     " does not exist (line i of one names the partner of line i of the other)");
  }
  const std::string vertices = parsing::readWholeFile(path, parsing::textLimits());
  return parseVertexListPair(vertices, path.string(), parsing::readWholeFile(partnerPath, parsing::textLimits()),
                             partnerPath.string(), pointCount);
}

}  // namespace

std::optional<fs::path> partnerVertexList(const fs::path& path) {
  const std::string name = path.filename().string();
  if (endsWith(name, ".sym.vts")) {
    return path.parent_path() / (name.substr(0, name.size() - 8) + ".vts");
  }
  if (endsWith(name, ".vts")) return path.parent_path() / (name.substr(0, name.size() - 4) + ".sym.vts");
  return std::nullopt;
}

SymmetryTruth readSymmetryTruth(const fs::path& path, std::size_t pointCount,
                                const std::optional<fs::path>& partnerList) {
  if (partnerList) return readVertexPair(path, *partnerList, pointCount);
  if (const auto partner = partnerVertexList(path)) return readVertexPair(path, *partner, pointCount);
  return parsePartnerList(parsing::readWholeFile(path, parsing::textLimits()), path.string(), pointCount);
}

SymmetryTruth parseVertexListPair(std::string_view vertices, const std::string& name, std::string_view partners,
                                  const std::string& partnerName, std::size_t pointCount) {
  const std::vector<int> first = parseVertexList(vertices, name, pointCount);
  const std::vector<int> second = parseVertexList(partners, partnerName, pointCount);
  if (first.size() != second.size()) {
    parsing::fail(partnerName, "has " + std::to_string(second.size()) + " vertex ids but " + name + " has " +
                                   std::to_string(first.size()) +
                                   " (line i of one names the partner of line i of the other)");
  }
  SymmetryTruth truth;
  truth.partners.resize(pointCount);
  for (std::size_t i = 0; i < first.size(); ++i) {
    addPartner(truth.partners[first[i]], second[i]);
    addPartner(truth.partners[second[i]], first[i]);
  }
  truth.pairCount = first.size();
  truth.files = {name, partnerName};
  return truth;
}

SymmetryTruth parsePartnerList(std::string_view text, const std::string& name, std::size_t pointCount) {
  if (text.empty()) parsing::fail(name, "the file is empty");
  parsing::LineReader reader(text, name, {.commas = false, .comment = '#'});
  SymmetryTruth truth;
  truth.partners.resize(pointCount);
  std::size_t point = 0;
  while (reader.next()) {
    if (point == pointCount) {
      reader.fail("more lines than the cloud's " + std::to_string(pointCount) + " points (one partner per point)");
    }
    const long long partner = lineInteger(reader, "0-based partner index (-1 for none)");
    if (partner < -1 || partner >= static_cast<long long>(pointCount)) {
      reader.fail("partner index " + std::to_string(partner) + " is out of range: expected -1 (none) or 0 to " +
                  std::to_string(pointCount - 1));
    }
    if (partner >= 0) {
      truth.partners[point].push_back(static_cast<int>(partner));
      ++truth.pairCount;
    }
    ++point;
  }
  if (point != pointCount) {
    parsing::fail(name, "has " + std::to_string(point) + " partner lines for " + std::to_string(pointCount) +
                            " points (one line per point, -1 for none)");
  }
  truth.files = {name};
  return truth;
}

std::vector<int> readPartLabels(const fs::path& path, std::size_t pointCount) {
  return parsePartLabels(parsing::readWholeFile(path, parsing::textLimits()), path.string(), pointCount);
}

std::vector<int> parsePartLabels(std::string_view text, const std::string& name, std::size_t pointCount) {
  constexpr long long kMaxLabel = 999999;
  if (text.empty()) parsing::fail(name, "the file is empty");
  parsing::LineReader reader(text, name, {.commas = false, .comment = '#'});
  std::vector<int> labels;
  labels.reserve(pointCount);
  while (reader.next()) {
    if (labels.size() == pointCount) {
      reader.fail("more lines than the cloud's " + std::to_string(pointCount) + " points (one part per point)");
    }
    const long long label = lineInteger(reader, "part label (-1 for none)");
    if (label < -1 || label > kMaxLabel) {
      reader.fail("part label " + std::to_string(label) + " is out of range: expected -1 (none) or 0 to " +
                  std::to_string(kMaxLabel));
    }
    labels.push_back(static_cast<int>(label));
  }
  if (labels.size() != pointCount) {
    parsing::fail(name, "has " + std::to_string(labels.size()) + " part lines for " + std::to_string(pointCount) +
                            " points (one line per point, -1 for none)");
  }
  return labels;
}

std::string formatPartLabels(const std::vector<int>& labels) {
  std::string text = "# symskel part labels: one line per point, -1 for none\n";
  for (int label : labels) text += std::to_string(label) + '\n';
  return text;
}

}  // namespace symskel::io
