// Joint skeletons as CSV: joint,x,y,z[,confidence] by name or index, with or without a header, or x,y,z rows in
// an SDK's order (docs/cli.md: Joint skeletons).
#include "joint_rows.h"

#include "symskel/core/error.h"
#include "symskel/io/parsing.h"

#include <array>
#include <cmath>
#include <string>

namespace symskel::io::joint_detail {

namespace {

using parsing::excerpt;
using parsing::fail;
using parsing::LineReader;

// ---- CSV ---------------------------------------------------------------------------------------------------

struct CsvColumns {
  Keys keys = Keys::Order;
  int key = -1;  ///< the joint / index column
  std::array<int, 3> xyz{-1, -1, -1};
  int confidence = -1;
  std::size_t count = 0;
  std::string layout;  ///< the columns as written, for messages ("joint,x,y,z")
};

CsvColumns headerColumns(const LineReader& reader) {
  CsvColumns columns;
  columns.count = reader.size();
  const auto set = [&](int& slot, std::size_t t) {
    if (slot >= 0) reader.fail("column " + excerpt(reader.token(t)) + " is given twice in the header");
    slot = static_cast<int>(t);
  };
  for (std::size_t t = 0; t < reader.size(); ++t) {
    const std::string name = normalisedName(reader.token(t));
    if (!columns.layout.empty()) columns.layout += ',';
    columns.layout += unquoted(reader.token(t));
    if (name == "joint" || name == "name" || name == "jointname" || name == "index" || name == "id") {
      set(columns.key, t);
      columns.keys = (name == "index" || name == "id") ? Keys::Indices : Keys::Names;
    } else if (name == "x" || name == "y" || name == "z") {
      set(columns.xyz[name[0] - 'x'], t);
    } else if (name == "confidence" || name == "confidencelevel" || name == "trackingstate" || name == "state") {
      set(columns.confidence, t);
    } else {
      reader.fail("unknown column " + excerpt(reader.token(t)) +
                  " in the header: expected joint (or index), x, y, z and optionally confidence");
    }
  }
  if (columns.key < 0 || columns.xyz[0] < 0 || columns.xyz[1] < 0 || columns.xyz[2] < 0) {
    reader.fail("expected a header with the columns joint (or index), x, y, z, found " + excerpt(reader.text()));
  }
  return columns;
}

JointRow csvRow(const LineReader& reader, const CsvColumns& columns, std::size_t rank) {
  if (reader.size() != columns.count) {
    reader.fail("expected " + std::to_string(columns.count) + " values (" + columns.layout + "), found " +
                std::to_string(reader.size()) + ": " + excerpt(reader.text()));
  }
  JointRow row;
  row.line = reader.line();
  std::string of;
  if (columns.keys == Keys::Names) {
    row.name = std::string(unquoted(reader.token(columns.key)));
    of = " of joint " + excerpt(row.name);
  } else if (columns.keys == Keys::Indices) {
    const std::optional<long long> index = parsing::toInteger(reader.token(columns.key));
    if (!index || *index < 0 || *index >= static_cast<long long>(kMaxJoints)) {
      reader.fail("expected a joint index 0 ... " + std::to_string(kMaxJoints - 1) + ", found " +
                  excerpt(reader.token(columns.key)));
    }
    row.index = static_cast<int>(*index);
    of = " of joint " + std::to_string(row.index);
  } else {
    row.index = static_cast<int>(rank);
  }
  core::Vec3 p;
  bool tracked = true;
  for (int c = 0; c < 3; ++c) {
    const std::string_view token = reader.token(columns.xyz[c]);
    const std::optional<double> value = parsing::toDouble(token);
    const std::string axis(1, static_cast<char>('x' + c));
    if (!value) reader.fail("expected a number for the " + axis + of + ", found " + excerpt(token));
    if (std::isinf(*value)) {
      reader.fail("expected a finite number (or nan for an untracked joint) for the " + axis + of + ", found " +
                  excerpt(token));
    }
    if (std::isnan(*value)) tracked = false;
    p[c] = *value;
  }
  if (columns.confidence >= 0) {
    const std::string_view token = reader.token(columns.confidence);
    const std::optional<double> confidence = confidenceOf(token);
    if (!confidence) reader.fail("expected " + std::string(kConfidenceExpected) + of + ", found " + excerpt(token));
    if (*confidence == 0) tracked = false;
  }
  if (tracked) row.position = p;
  return row;
}

}  // namespace

JointSkeleton readCsv(std::string_view text, const std::string& file) {
  LineReader reader(text, file, {.commas = true, .comment = '#'});
  if (!reader.next()) fail(file, "expected joint rows (joint,x,y,z or x,y,z), found only blank lines and comments");
  CsvColumns columns;
  bool haveRow = true;
  const bool namedWithoutHeader = sdksWithJoint(normalisedName(reader.token(0))) != 0;
  if (namedWithoutHeader) {
    if (reader.size() != 4 && reader.size() != 5) {
      reader.fail("expected joint,x,y,z or joint,x,y,z,confidence (4 or 5 values) per joint, found " +
                  std::to_string(reader.size()) + " values: " + excerpt(reader.text()));
    }
    columns.keys = Keys::Names;
    columns.count = reader.size();
    columns.key = 0;
    columns.xyz = {1, 2, 3};
    columns.confidence = columns.count == 5 ? 4 : -1;
    columns.layout = columns.count == 5 ? "joint,x,y,z,confidence" : "joint,x,y,z";
  } else if (parsing::toDouble(reader.token(0))) {
    if (reader.size() != 3 && reader.size() != 4) {
      reader.fail(
          "expected x,y,z or x,y,z,confidence (3 or 4 numbers) per joint, or a header such as joint,x,y,z, "
          "found " +
          std::to_string(reader.size()) + " values: " + excerpt(reader.text()));
    }
    columns.count = reader.size();
    columns.xyz = {0, 1, 2};
    columns.confidence = columns.count == 4 ? 3 : -1;
    columns.layout = columns.count == 4 ? "x,y,z,confidence" : "x,y,z";
  } else {
    columns = headerColumns(reader);
    haveRow = reader.next();
  }
  std::vector<JointRow> rows;
  std::size_t lastLine = reader.line();
  for (; haveRow; haveRow = reader.next()) {
    // A joint set is small; more rows than the largest SDK has joints cannot be one body.
    if (rows.size() == kMaxJoints) {
      reader.fail("expected at most " + std::to_string(kMaxJoints) + " joint rows (one body), found more");
    }
    rows.push_back(csvRow(reader, columns, rows.size()));
    lastLine = reader.line();
  }
  return assemble(rows, columns.keys, std::nullopt, file, lastLine);
}

}  // namespace symskel::io::joint_detail
