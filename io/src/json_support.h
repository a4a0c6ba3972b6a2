// What the JSON readers (parameters, results, joints) share beyond nlohmann::json: a bound on nesting, checked
// before parsing, and excerpts of values for messages that never serialise a whole value.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace symskel::io::json_support {

/// The deepest nesting of arrays and objects a SymSkel JSON file may have. The deepest SymSkel writes is 4
/// (result → regions → region → samples); 64 leaves room for hand-written files and keeps every walk over a
/// parsed value (nlohmann's own dump(), comparisons) far from the stack's end.
inline constexpr std::size_t kMaxDepth = 64;

/// The offset of the first '[' or '{' nested deeper than kMaxDepth (outside strings), or nothing. One pass over
/// the text, no allocation: a file of 100,000 '[' is refused before nlohmann builds anything.
[[nodiscard]] std::optional<std::size_t> tooDeepAt(std::string_view text);

/// A key given twice in one object: the key as written (escapes not decoded) and the offsets of both.
struct DuplicateKey {
  std::string key;
  std::size_t first = 0;
  std::size_t second = 0;
};

/// The first key that one object of `text` (valid JSON, no deeper than kMaxDepth) gives twice, or nothing. JSON
/// leaves duplicates to the reader and nlohmann keeps the last silently; SymSkel's readers refuse them. Keys are
/// compared as written.
[[nodiscard]] std::optional<DuplicateKey> duplicateKeyAt(std::string_view text);

/// The 1-based line of `offset` in `text`.
[[nodiscard]] std::size_t lineAt(std::string_view text, std::size_t offset);

/// "nesting deeper than 64 levels of arrays and objects", for the readers' messages.
[[nodiscard]] std::string tooDeepMessage();

/// `value` as compact JSON cut after about `limit` characters ("..." then), without serialising the rest of it:
/// a value of millions of elements costs `limit` characters. Control characters are escaped as JSON does.
[[nodiscard]] std::string excerpt(const nlohmann::json& value, std::size_t limit = 40);

}  // namespace symskel::io::json_support
