// Parsing helpers shared by the cloud and skeleton readers: whole-file loading, a line tokenizer that knows
// its line numbers, number parsing with finiteness checks, and the PLY and OBJ parsers (both formats hold
// clouds as well as skeletons). Every failure is an InputError "FILE:LINE: what" or "FILE: byte N: what".
#pragma once

#include "symskel/core/types.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace symskel::io::parsing {

/// How readWholeFile bounds a read.
struct ReadLimits {
  std::uint64_t maxBytes = 0;  ///< a larger file is refused before it is read (0: no bound)
  const char* kind = "";       ///< what the file is, for that message ("skeleton", "parameter")
  bool text = false;           ///< a text format: a NUL byte in its first 4 kB is refused before the rest is read
  std::string_view magic;      ///< the file must start with these bytes (checked before the rest is read)
  const char* magicWhat = "";  ///< the message when it does not ("expected 'ply' on the first line")
  /// Checked after the first 4 kB (a file not of its format is named as such first): the memory loading the
  /// file takes, `memoryPerByte` × its size (checkLoadMemory), against `memoryLimit` (0: none).
  double memoryPerByte = 0;
  std::uint64_t memoryLimit = 0;
};

/// Size bounds of the formats whose size does not follow from the data they describe (docs/cli.md: Limits). Every
/// real file is far below: the 99,985-node skeleton of tests/cli is 4 MB, a parameter file 3 kB.
inline constexpr std::uint64_t kMaxSkeletonFileBytes = std::uint64_t{256} << 20;
inline constexpr std::uint64_t kMaxParamsFileBytes = std::uint64_t{1} << 20;
inline constexpr std::uint64_t kMaxJointFileBytes = std::uint64_t{64} << 20;
inline constexpr std::uint64_t kMaxResultFileBytes = std::uint64_t{1} << 30;

/// The whole file as bytes, read in chunks. Throws InputError if it is missing, unreadable, a folder, not a
/// regular file (a FIFO, a device, a socket: refused without waiting on it), larger than `limits.maxBytes`,
/// (for text) binary in its first 4 kB, not starting with `limits.magic`, or empty.
[[nodiscard]] std::string readWholeFile(const std::filesystem::path& path, const ReadLimits& limits = {});
/// The limits of a text format of no size bound: a NUL byte in the first 4 kB is refused (a binary file named
/// as a truth, index or flag list is said to be one, not read as numbers).
[[nodiscard]] inline ReadLimits textLimits() {
  ReadLimits limits;
  limits.text = true;
  return limits;
}

[[noreturn]] void fail(const std::string& file, const std::string& what);
[[noreturn]] void failAtLine(const std::string& file, std::size_t line, const std::string& what);
[[noreturn]] void failAtByte(const std::string& file, std::size_t byte, const std::string& what);

/// The whole token as a number (nan and inf included), or nothing.
[[nodiscard]] std::optional<double> toDouble(std::string_view token);
[[nodiscard]] std::optional<long long> toInteger(std::string_view token);

/// `value` for an error message (integers without a decimal point).
[[nodiscard]] std::string formatNumber(double value);

/// `text` shortened to a few dozen characters for an error message.
[[nodiscard]] std::string excerpt(std::string_view text);

/// The what() of an nlohmann::json exception for a message: without its "[json.exception.NAME.ID] " prefix and
/// the "parse error at line L, column C: " that the caller replaces by its own place, the text last read (which
/// can be the rest of the file) shortened.
[[nodiscard]] std::string jsonErrorText(std::string_view what);

/// Reads non-blank lines one by one and splits them into tokens (whitespace, and commas if asked). Lines end
/// with \n or \r\n.
class LineReader {
 public:
  struct Options {
    bool commas = false;  ///< commas separate tokens too (CSV)
    char comment = '\0';  ///< text from this character to the end of the line is ignored ('\0': none)
  };
  LineReader(std::string_view text, std::string file, Options options);
  LineReader(std::string_view text, std::string file) : LineReader(text, std::move(file), Options{}) {}

  /// Moves to the next line with at least one token; false at the end of the text.
  bool next();

  [[nodiscard]] std::size_t line() const { return m_line; }           ///< 1-based number of the current line
  [[nodiscard]] std::size_t size() const { return m_tokens.size(); }  ///< tokens on the current line
  [[nodiscard]] std::string_view token(std::size_t i) const { return m_tokens[i]; }
  [[nodiscard]] std::string_view text() const { return m_text; }  ///< the current line
  [[nodiscard]] std::size_t endOffset() const { return m_pos; }   ///< first byte after the current line
  [[nodiscard]] std::size_t remainingBytes() const { return m_all.size() - m_pos; }
  [[nodiscard]] const std::string& file() const { return m_file; }

  [[noreturn]] void fail(const std::string& what) const;
  /// Fails unless the line has at least `count` tokens; `what` names them ("x y z").
  void expectTokens(std::size_t count, std::string_view what) const;
  /// Token `i` as a finite number / an integer; `what` names it in the message.
  [[nodiscard]] double number(std::size_t i, std::string_view what) const;
  [[nodiscard]] long long integer(std::size_t i, std::string_view what) const;
  /// Tokens i, i+1, i+2 as a finite point.
  [[nodiscard]] core::Vec3 point(std::size_t i, std::string_view what) const;

 private:
  std::string_view m_all;
  std::string m_file;
  Options m_options;
  std::size_t m_pos = 0;
  std::size_t m_line = 0;
  std::size_t m_newline = 0;  // the first '\n' at or after m_pos once found (npos: none), so that a file of lone
                              // CRs is not searched to its end for every line
  bool m_newlineKnown = false;
  std::string_view m_text;
  std::vector<std::string_view> m_tokens;
};

/// Fails (at the reader's line) unless `count` items of at least `minBytes` bytes each fit in the rest of the
/// file: a header whose count lies must not make the reader allocate for it.
void checkCountFits(const LineReader& reader, std::size_t count, std::size_t minBytes, std::string_view what);

// ---- PLY -------------------------------------------------------------------------------------------------

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;  ///< the item type of a list
  bool isList = false;
  PlyType countType = PlyType::UInt8;
  bool deferred = false;   ///< left in the file's bytes (PlyDeferral): read with PlyElement::scalar, no column
  std::size_t offset = 0;  ///< binary records of a fixed size: bytes from the start of a record
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
  std::vector<std::vector<double>> scalars;          ///< per property: #count values (empty for list properties)
  std::vector<std::vector<double>> listItems;        ///< per list property: all items, concatenated
  std::vector<std::vector<std::size_t>> listStarts;  ///< per list property: #count + 1 offsets into listItems
  std::size_t headerLine = 0;                        ///< line of the `element` statement
  std::size_t firstLine = 0;                         ///< ascii: line of the first instance (one instance per line)
  std::size_t firstByte = 0;                         ///< binary: offset of the first instance
  std::size_t recordSize = 0;                        ///< binary: bytes per instance if the element has no list, else 0
  std::string_view records;                          ///< binary, fixed size: the instances' bytes (in the file's)
  bool swapBytes = false;                            ///< binary: the file's byte order is not the machine's

  /// Index of the property called `name`, or -1.
  [[nodiscard]] int property(std::string_view name) const;
  /// Value `index` of the scalar property `p`, from its column or, deferred, from the file's bytes.
  [[nodiscard]] double scalar(std::size_t p, std::size_t index) const;
};

/// Scalar properties of one element that parsePly leaves in the file's bytes, where that element's records have a
/// fixed size (binary, no list properties), instead of decoding them into columns of doubles: PlyData::points
/// reads them from there straight into the points: for a large cloud the columns would cost as much memory again
/// as the points and a third of the reading time. The bytes given to parsePly must then outlive the PlyData.
struct PlyDeferral {
  std::string_view element;
  std::vector<std::string_view> properties;
};

struct PlyData {
  std::string file;
  bool binary = false;
  std::vector<PlyElement> elements;

  [[nodiscard]] const PlyElement* element(std::string_view name) const;
  /// Fails at the place of instance `index` of `element` (its line, or its byte offset where known).
  [[noreturn]] void fail(const PlyElement& element, std::size_t index, const std::string& what) const;
  /// Fails at the `element` statement of the header.
  [[noreturn]] void failInHeader(const PlyElement& element, const std::string& what) const;
  /// The x y z columns of `element`, checked to exist and be finite.
  [[nodiscard]] std::vector<core::Vec3> points(const PlyElement& element, std::string_view x = "x",
                                               std::string_view y = "y", std::string_view z = "z") const;
};

/// Parses an ascii, binary_little_endian or binary_big_endian PLY: every element and property is read (list
/// properties included) so that unknown ones are skipped correctly; counts are checked against the file size.
[[nodiscard]] PlyData parsePly(std::string_view bytes, const std::string& file, const PlyDeferral& deferral = {});

[[nodiscard]] bool isFloatType(PlyType type);

// ---- OBJ -------------------------------------------------------------------------------------------------

struct ObjData {
  std::vector<core::Vec3> vertices;                 ///< `v x y z`
  std::vector<std::array<std::uint8_t, 3>> colors;  ///< `v x y z r g b` (0…1) when every vertex has them
  std::vector<core::Vec3> normals;                  ///< `vn`
  std::vector<std::vector<int>> faces;              ///< `f`, 0-based vertex indices
  std::vector<std::vector<int>> polylines;          ///< `l`, 0-based vertex indices
  std::vector<std::size_t> polylineLines;           ///< line of each polyline
};

/// Parses the geometry statements of a Wavefront OBJ (v, vn, f, l; others ignored). Indices are 1-based,
/// negative ones relative to the vertices read so far; every index is checked against the vertex count.
[[nodiscard]] ObjData parseObj(std::string_view text, const std::string& file);

}  // namespace symskel::io::parsing
