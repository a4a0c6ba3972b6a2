#include "symskel/io/parsing.h"

#include "symskel/core/error.h"
#include "symskel/core/memory.h"
#include "symskel/io/memory_limit.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <system_error>

namespace symskel::io::parsing {

std::string formatNumber(double value) {
  std::ostringstream out;
  out.precision(15);
  out << value;
  return out.str();
}

namespace {

/// Editors on Windows start UTF-8 text with this mark; it is not part of the first line (issue 25, item 8).
constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

std::string formatPoint(const core::Vec3& p) {
  std::string text = "(";
  text += formatNumber(p.x()) + ", " + formatNumber(p.y()) + ", " + formatNumber(p.z()) + ")";
  return text;
}

bool isSeparator(char c, bool commas) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f' || (commas && c == ',');
}

std::string_view withoutPlus(std::string_view token) {
  if (token.size() > 1 && token.front() == '+') token.remove_prefix(1);
  return token;
}

}  // namespace

namespace {

/// What a file that is not a regular one is, for a message.
std::string kindOfFile(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

/// Closes a file descriptor on every path out.
struct FileDescriptor {
  int fd = -1;
  ~FileDescriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string readWholeFile(const std::filesystem::path& path, const ReadLimits& limits) {
  const std::string file = path.string();
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused below); cleared for the reads.
  FileDescriptor in{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
  if (in.fd < 0) {
    const int error = errno;
    if (error == ENOENT) fail(file, "no such file");
    if (error == ELOOP) fail(file, "too many levels of symbolic links");
    if (error == EISDIR) fail(file, "expected a file, found a folder");
    fail(file, std::string("cannot open the file for reading: ") + std::strerror(error));
  }
  struct stat info {};
  if (::fstat(in.fd, &info) != 0) fail(file, std::string("cannot read the file: ") + std::strerror(errno));
  if (S_ISDIR(info.st_mode)) fail(file, "expected a file, found a folder");
  if (!S_ISREG(info.st_mode)) fail(file, "expected a regular file, found " + kindOfFile(info.st_mode));
  const int flags = ::fcntl(in.fd, F_GETFL);
  if (flags >= 0) ::fcntl(in.fd, F_SETFL, flags & ~O_NONBLOCK);
  const auto size = static_cast<std::uint64_t>(info.st_size);
  if (limits.maxBytes != 0 && size > limits.maxBytes) {
    fail(file, "the file is " + core::formatBytes(size) + ", more than the " + core::formatBytes(limits.maxBytes) +
                   " a " + limits.kind + " file may have (docs/cli.md: Limits)");
  }
  std::string bytes;
  constexpr std::size_t kChunk = std::size_t{1} << 20;
  constexpr std::size_t kHead = 4096;
  bytes.reserve(kHead);
  bool headChecked = false;
  for (;;) {
    const std::size_t at = bytes.size();
    // The head first, then large chunks up to the size, then small reads to see the end (or growth).
    std::size_t want = kHead;
    if (at >= kHead && at < size) want = std::min<std::uint64_t>(kChunk, size - at);
    if (at < kHead) want = kHead - at;
    bytes.resize(at + want);
    const ssize_t got = ::read(in.fd, bytes.data() + at, want);
    if (got < 0) {
      if (errno == EINTR) {
        bytes.resize(at);
        continue;
      }
      fail(file, std::string("cannot read the file: ") + std::strerror(errno));
    }
    bytes.resize(at + static_cast<std::size_t>(got));
    if (!headChecked && (bytes.size() >= kHead || got == 0)) {
      headChecked = true;
      std::string_view head(bytes);
      if (head.starts_with(kUtf8ByteOrderMark)) head.remove_prefix(kUtf8ByteOrderMark.size());
      if (!limits.magic.empty() && !head.starts_with(limits.magic)) fail(file, limits.magicWhat);
      if (const std::size_t nul = bytes.find('\0'); limits.text && nul != std::string::npos) {
        failAtByte(file, nul, "a NUL byte: expected a text file (is it binary, or the wrong file?)");
      }
      if (limits.memoryLimit != 0) checkLoadMemory(file, size, limits.memoryPerByte, limits.memoryLimit);
      bytes.reserve(static_cast<std::size_t>(size) + kHead);  // the size, and room to see the end of the file
      core::adviseHugePages(bytes.data(), bytes.capacity());
    }
    if (got == 0) break;
    // A text file is refused at its first NUL byte wherever it lies, not read on to its end (an OBJ followed by
    // gigabytes of zeros, as a sparse or damaged file is).
    if (limits.text) {
      const char* chunk = bytes.data() + at;
      if (const void* nul = std::memchr(chunk, '\0', static_cast<std::size_t>(got)); nul != nullptr) {
        failAtByte(file, at + static_cast<std::size_t>(static_cast<const char*>(nul) - chunk),
                   "a NUL byte: expected a text file (is it binary, or the wrong file?)");
      }
    }
    if (limits.maxBytes != 0 && bytes.size() > limits.maxBytes) {  // grown while read, or a size that lied
      fail(file, "the file has more than the " + core::formatBytes(limits.maxBytes) + " a " + limits.kind +
                     " file may have (docs/cli.md: Limits)");
    }
  }
  if (bytes.empty()) fail(file, "the file is empty");
  return bytes;
}

void fail(const std::string& file, const std::string& what) { throw InputError(file + ": " + what); }

void failAtLine(const std::string& file, std::size_t line, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ": " + what);
}

void failAtByte(const std::string& file, std::size_t byte, const std::string& what) {
  throw InputError(file + ": byte " + std::to_string(byte) + ": " + what);
}

std::optional<double> toDouble(std::string_view token) {
  token = withoutPlus(token);
  double value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size() || token.empty()) return std::nullopt;
  return value;
}

std::optional<long long> toInteger(std::string_view token) {
  token = withoutPlus(token);
  long long value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size() || token.empty()) return std::nullopt;
  return value;
}

std::string excerpt(std::string_view text) { return quotedExcerpt(text); }

std::string jsonErrorText(std::string_view what) {
  std::string text(what);
  if (const std::size_t end = text.find("] "); end != std::string::npos) text.erase(0, end + 2);
  if (text.starts_with("parse error")) {
    if (const std::size_t end = text.find(": "); end != std::string::npos) text.erase(0, end + 2);
  }
  // "...; last read: 'TOKEN'[; expected ...]": the token is as long as the input after the error.
  constexpr std::string_view kLastRead = "; last read: '";
  const std::size_t start = text.find(kLastRead);
  if (start != std::string::npos) {
    const std::size_t tokenStart = start + kLastRead.size();
    // The parser's own "expected ..." names a token kind in a few words; a longer tail is the input's text (which
    // may hold "'; expected " itself), so the token then runs to the end.
    constexpr std::string_view kExpected = "'; expected ";
    constexpr std::size_t kLongestKind = 48;
    std::size_t tokenEnd = text.rfind(kExpected);
    if (tokenEnd == std::string::npos || tokenEnd < tokenStart ||
        text.size() - tokenEnd - kExpected.size() > kLongestKind) {
      tokenEnd = text.ends_with('\'') && text.size() > tokenStart ? text.size() - 1 : text.size();
    }
    const std::string token = excerpt(std::string_view(text).substr(tokenStart, tokenEnd - tokenStart));
    text = text.substr(0, start) + "; last read: " + token + (tokenEnd < text.size() ? text.substr(tokenEnd + 1) : "");
  }
  return text;
}

// ---- LineReader -----------------------------------------------------------------------------------------

LineReader::LineReader(std::string_view text, std::string file, Options options)
    : m_all(text), m_file(std::move(file)), m_options(options) {
  // A UTF-8 byte-order mark (editors on Windows write one) is not part of the first line.
  if (m_all.starts_with(kUtf8ByteOrderMark)) m_pos = kUtf8ByteOrderMark.size();
}

bool LineReader::next() {
  while (m_pos < m_all.size()) {
    if (!m_newlineKnown || (m_newline != std::string_view::npos && m_newline < m_pos)) {
      m_newline = m_all.find('\n', m_pos);
      m_newlineKnown = true;
    }
    std::size_t end = m_newline == std::string_view::npos ? m_all.size() : m_newline;
    std::size_t after = m_newline == std::string_view::npos ? m_all.size() : m_newline + 1;
    // Line ends are LF, CR LF and, in files of the classic Mac OS, a lone CR (without this a whole file of them
    // read as one line: an OBJ as a single point).
    const std::size_t cr = m_all.substr(m_pos, end - m_pos).find('\r');
    if (cr != std::string_view::npos && m_pos + cr + 1 < end) {
      end = m_pos + cr;
      after = end + 1;
    }
    m_text = m_all.substr(m_pos, end - m_pos);
    m_pos = after;
    ++m_line;
    if (!m_text.empty() && m_text.back() == '\r') m_text.remove_suffix(1);
    if (m_options.comment != '\0') m_text = m_text.substr(0, m_text.find(m_options.comment));
    m_tokens.clear();
    std::size_t i = 0;
    while (i < m_text.size()) {
      while (i < m_text.size() && isSeparator(m_text[i], m_options.commas)) ++i;
      const std::size_t start = i;
      while (i < m_text.size() && !isSeparator(m_text[i], m_options.commas)) ++i;
      if (i > start) m_tokens.push_back(m_text.substr(start, i - start));
    }
    if (!m_tokens.empty()) return true;
  }
  m_tokens.clear();
  m_text = {};
  return false;
}

void LineReader::fail(const std::string& what) const { failAtLine(m_file, m_line, what); }

void LineReader::expectTokens(std::size_t count, std::string_view what) const {
  if (size() < count) {
    fail("expected " + std::string(what) + " (" + std::to_string(count) + " values), found " + std::to_string(size()) +
         ": " + excerpt(m_text));
  }
}

double LineReader::number(std::size_t i, std::string_view what) const {
  const std::string_view t = i < size() ? token(i) : std::string_view();
  const std::optional<double> value = toDouble(t);
  if (!value) fail("expected a number for " + std::string(what) + ", found " + excerpt(t));
  if (!std::isfinite(*value)) fail("expected a finite number for " + std::string(what) + ", found " + excerpt(t));
  return *value;
}

long long LineReader::integer(std::size_t i, std::string_view what) const {
  const std::string_view t = i < size() ? token(i) : std::string_view();
  const std::optional<long long> value = toInteger(t);
  if (!value) fail("expected an integer for " + std::string(what) + ", found " + excerpt(t));
  return *value;
}

core::Vec3 LineReader::point(std::size_t i, std::string_view what) const {
  const std::string w(what);
  return {number(i, w + " x"), number(i + 1, w + " y"), number(i + 2, w + " z")};
}

void checkCountFits(const LineReader& reader, std::size_t count, std::size_t minBytes, std::string_view what) {
  // +1: the last line may lack its newline.
  if (minBytes > 0 && count > (reader.remainingBytes() + 1) / minBytes) {
    reader.fail("the header declares " + std::to_string(count) + " " + std::string(what) + ", but the remaining " +
                std::to_string(reader.remainingBytes()) + " bytes can hold at most " +
                std::to_string((reader.remainingBytes() + 1) / minBytes));
  }
}

// ---- PLY ------------------------------------------------------------------------------------------------

namespace {

std::optional<PlyType> plyType(std::string_view name) {
  if (name == "char" || name == "int8") return PlyType::Int8;
  if (name == "uchar" || name == "uint8") return PlyType::UInt8;
  if (name == "short" || name == "int16") return PlyType::Int16;
  if (name == "ushort" || name == "uint16") return PlyType::UInt16;
  if (name == "int" || name == "int32") return PlyType::Int32;
  if (name == "uint" || name == "uint32") return PlyType::UInt32;
  if (name == "float" || name == "float32") return PlyType::Float32;
  if (name == "double" || name == "float64") return PlyType::Float64;
  return std::nullopt;
}

std::size_t plySize(PlyType type) {
  switch (type) {
    case PlyType::Int8:
    case PlyType::UInt8:
      return 1;
    case PlyType::Int16:
    case PlyType::UInt16:
      return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32:
      return 4;
    case PlyType::Float64:
      return 8;
  }
  return 0;
}

template <class T>
double load(const char* data, bool swap) {
  std::array<char, sizeof(T)> raw;
  std::memcpy(raw.data(), data, sizeof(T));
  if (swap) std::reverse(raw.begin(), raw.end());
  T value;
  std::memcpy(&value, raw.data(), sizeof(T));
  return static_cast<double>(value);
}

double loadPly(const char* data, PlyType type, bool swap) {
  switch (type) {
    case PlyType::Int8:
      return load<std::int8_t>(data, swap);
    case PlyType::UInt8:
      return load<std::uint8_t>(data, swap);
    case PlyType::Int16:
      return load<std::int16_t>(data, swap);
    case PlyType::UInt16:
      return load<std::uint16_t>(data, swap);
    case PlyType::Int32:
      return load<std::int32_t>(data, swap);
    case PlyType::UInt32:
      return load<std::uint32_t>(data, swap);
    case PlyType::Float32:
      return load<float>(data, swap);
    case PlyType::Float64:
      return load<double>(data, swap);
  }
  return 0;
}

/// A list length read from the file: a non-negative integer.
bool isValidLength(double n) { return n >= 0 && n == std::floor(n) && n < 1e18; }

void prepareStorage(PlyElement& element, std::size_t count) {
  element.scalars.assign(element.properties.size(), {});
  element.listItems.assign(element.properties.size(), {});
  element.listStarts.assign(element.properties.size(), {});
  for (std::size_t p = 0; p < element.properties.size(); ++p) {
    if (element.properties[p].isList) {
      element.listStarts[p].reserve(count + 1);
      element.listStarts[p].push_back(0);
    } else if (!element.properties[p].deferred) {
      element.scalars[p].reserve(count);
    }
  }
}

void readAsciiElement(PlyElement& element, LineReader& reader) {
  // Every instance needs at least one token ("0 ") per property.
  checkCountFits(reader, element.count, 2 * element.properties.size(), "'" + element.name + "' elements");
  prepareStorage(element, element.count);
  for (std::size_t i = 0; i < element.count; ++i) {
    if (!reader.next()) {
      reader.fail("the file ends after " + std::to_string(i) + " of " + std::to_string(element.count) + " '" +
                  element.name + "' elements");
    }
    if (i == 0) element.firstLine = reader.line();
    std::size_t t = 0;
    const auto value = [&](const std::string& what) {
      if (t >= reader.size()) {
        reader.fail("expected " + what + " of " + element.name + " " + std::to_string(i) +
                    ", found the end of the line");
      }
      const std::optional<double> v = toDouble(reader.token(t));
      if (!v) reader.fail("expected a number for " + what + ", found " + excerpt(reader.token(t)));
      ++t;
      return *v;
    };
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      if (!property.isList) {
        element.scalars[p].push_back(value("property '" + property.name + "'"));
        continue;
      }
      const double length = value("the length of list '" + property.name + "'");
      if (!isValidLength(length)) reader.fail("expected a list length >= 0, found " + formatNumber(length));
      for (std::size_t k = 0; k < static_cast<std::size_t>(length); ++k) {
        element.listItems[p].push_back(value("item " + std::to_string(k) + " of list '" + property.name + "'"));
      }
      element.listStarts[p].push_back(element.listItems[p].size());
    }
    if (t != reader.size()) {
      reader.fail("expected " + std::to_string(t) + " values for " + element.name + " " + std::to_string(i) +
                  ", found " + std::to_string(reader.size()));
    }
  }
}

void readBinaryElement(PlyElement& element, std::string_view bytes, std::size_t& pos, bool swap,
                       const std::string& file) {
  std::size_t minSize = 0;
  bool hasList = false;
  for (const PlyProperty& property : element.properties) {
    minSize += plySize(property.isList ? property.countType : property.type);
    hasList = hasList || property.isList;
  }
  element.firstByte = pos;
  element.recordSize = hasList ? 0 : minSize;
  const std::size_t remaining = bytes.size() - pos;
  if (element.count > remaining / minSize) {
    failAtByte(file, pos,
               "the header declares " + std::to_string(element.count) + " '" + element.name +
                   "' elements of at least " + std::to_string(minSize) + " bytes, but only " +
                   std::to_string(remaining) + " bytes follow");
  }
  prepareStorage(element, element.count);
  if (!hasList) {
    // Records of a fixed size, all present (checked above): each property is one strided column, read with its
    // type fixed outside the loop, not dispatched per value as in the loop below.
    std::size_t offset = 0;
    element.records = bytes.substr(pos, element.count * minSize);
    element.swapBytes = swap;
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyType type = element.properties[p].type;
      element.properties[p].offset = offset;
      if (element.properties[p].deferred) {
        offset += plySize(type);
        continue;
      }
      std::vector<double>& column = element.scalars[p];
      const char* at = bytes.data() + pos + offset;
      const auto fill = [&]<class T>(T) {
        for (std::size_t i = 0; i < element.count; ++i) column.push_back(load<T>(at + i * minSize, swap));
      };
      switch (type) {
        case PlyType::Int8:
          fill(std::int8_t{});
          break;
        case PlyType::UInt8:
          fill(std::uint8_t{});
          break;
        case PlyType::Int16:
          fill(std::int16_t{});
          break;
        case PlyType::UInt16:
          fill(std::uint16_t{});
          break;
        case PlyType::Int32:
          fill(std::int32_t{});
          break;
        case PlyType::UInt32:
          fill(std::uint32_t{});
          break;
        case PlyType::Float32:
          fill(float{});
          break;
        case PlyType::Float64:
          fill(double{});
          break;
      }
      offset += plySize(type);
    }
    pos += element.count * minSize;
    return;
  }
  for (std::size_t i = 0; i < element.count; ++i) {
    const auto take = [&](PlyType type) {
      const std::size_t size = plySize(type);
      if (bytes.size() - pos < size) {
        failAtByte(
            file, pos,
            "the file ends inside " + element.name + " " + std::to_string(i) + " of " + std::to_string(element.count));
      }
      const double v = loadPly(bytes.data() + pos, type, swap);
      pos += size;
      return v;
    };
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      if (!property.isList) {
        element.scalars[p].push_back(take(property.type));
        continue;
      }
      const std::size_t lengthAt = pos;
      const double length = take(property.countType);
      if (!isValidLength(length)) {
        failAtByte(file, lengthAt,
                   "expected a list length >= 0 for '" + property.name + "', found " + formatNumber(length));
      }
      const auto n = static_cast<std::size_t>(length);
      if (n > (bytes.size() - pos) / plySize(property.type)) {
        failAtByte(file, lengthAt,
                   "list '" + property.name + "' of " + element.name + " " + std::to_string(i) + " has " +
                       std::to_string(n) + " items, more than the rest of the file holds");
      }
      for (std::size_t k = 0; k < n; ++k) element.listItems[p].push_back(take(property.type));
      element.listStarts[p].push_back(element.listItems[p].size());
    }
  }
}

}  // namespace

bool isFloatType(PlyType type) { return type == PlyType::Float32 || type == PlyType::Float64; }

int PlyElement::property(std::string_view name) const {
  for (std::size_t p = 0; p < properties.size(); ++p) {
    if (properties[p].name == name) return static_cast<int>(p);
  }
  return -1;
}

const PlyElement* PlyData::element(std::string_view name) const {
  for (const PlyElement& e : elements) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

void PlyData::fail(const PlyElement& element, std::size_t index, const std::string& what) const {
  const std::string message = element.name + " " + std::to_string(index) + ": " + what;
  if (!binary) failAtLine(file, element.firstLine + index, message);
  failAtByte(file, element.firstByte + index * element.recordSize, message);
}

void PlyData::failInHeader(const PlyElement& element, const std::string& what) const {
  failAtLine(file, element.headerLine, what);
}

double PlyElement::scalar(std::size_t p, std::size_t index) const {
  const PlyProperty& property = properties[p];
  if (!property.deferred) return scalars[p][index];
  return loadPly(records.data() + index * recordSize + property.offset, property.type, swapBytes);
}

std::vector<core::Vec3> PlyData::points(const PlyElement& element, std::string_view x, std::string_view y,
                                        std::string_view z) const {
  std::array<int, 3> columns{};
  const std::array<std::string_view, 3> names{x, y, z};
  for (int c = 0; c < 3; ++c) {
    columns[c] = element.property(names[c]);
    if (columns[c] < 0 || element.properties[columns[c]].isList) {
      failInHeader(element,
                   "expected a scalar property '" + std::string(names[c]) + "' in element '" + element.name + "'");
    }
  }
  std::vector<core::Vec3> result;
  result.reserve(element.count);
  core::adviseHugePages(result.data(), element.count * sizeof(core::Vec3));
  const auto checked = [&](std::size_t i, const core::Vec3& p) {
    if (!p.allFinite()) fail(element, i, "expected finite coordinates, found " + formatPoint(p));
    result.push_back(p);
  };
  const auto deferred = [&](int c) {
    const PlyProperty& property = element.properties[columns[c]];
    return property.deferred && property.type == PlyType::Float32;
  };
  if (deferred(0) && deferred(1) && deferred(2) && !element.swapBytes) {
    // Floats in the machine's byte order, straight from the records, without a conversion per value.
    std::array<std::size_t, 3> offsets{};
    for (int c = 0; c < 3; ++c) offsets[c] = element.properties[columns[c]].offset;
    const char* record = element.records.data();
    for (std::size_t i = 0; i < element.count; ++i, record += element.recordSize) {
      std::array<float, 3> v{};
      for (int c = 0; c < 3; ++c) std::memcpy(&v[c], record + offsets[c], sizeof(float));
      checked(i, core::Vec3(v[0], v[1], v[2]));
    }
    return result;
  }
  for (std::size_t i = 0; i < element.count; ++i) {
    checked(i, core::Vec3(element.scalar(columns[0], i), element.scalar(columns[1], i), element.scalar(columns[2], i)));
  }
  return result;
}

PlyData parsePly(std::string_view bytes, const std::string& file, const PlyDeferral& deferral) {
  PlyData ply;
  ply.file = file;
  LineReader reader(bytes, file);
  if (!reader.next() || reader.size() != 1 || reader.token(0) != "ply") {
    reader.fail("expected 'ply' on the first line, found " + excerpt(reader.text()));
  }
  enum class Format { None, Ascii, Little, Big } format = Format::None;
  bool ended = false;
  while (!ended && reader.next()) {
    const std::string_view keyword = reader.token(0);
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      ended = true;
    } else if (keyword == "format") {
      reader.expectTokens(3, "format TYPE VERSION");
      const std::string_view type = reader.token(1);
      if (type == "ascii") {
        format = Format::Ascii;
      } else if (type == "binary_little_endian") {
        format = Format::Little;
      } else if (type == "binary_big_endian") {
        format = Format::Big;
      } else {
        reader.fail("expected ascii, binary_little_endian or binary_big_endian, found " + excerpt(type));
      }
    } else if (keyword == "element") {
      reader.expectTokens(3, "element NAME COUNT");
      const long long count = reader.integer(2, "the element count");
      if (count < 0) reader.fail("expected an element count >= 0, found " + std::to_string(count));
      PlyElement element;
      element.name = std::string(reader.token(1));
      element.count = static_cast<std::size_t>(count);
      element.headerLine = reader.line();
      ply.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (ply.elements.empty()) reader.fail("expected an 'element' line before the first 'property'");
      PlyProperty property;
      const bool isList = reader.size() > 1 && reader.token(1) == "list";
      reader.expectTokens(isList ? 5 : 3, isList ? "property list COUNT_TYPE ITEM_TYPE NAME" : "property TYPE NAME");
      const std::size_t typeToken = isList ? 3 : 1;
      const std::optional<PlyType> type = plyType(reader.token(typeToken));
      if (!type)
        reader.fail("expected a PLY type (char, uchar, short, ..., double), found " + excerpt(reader.token(typeToken)));
      property.type = *type;
      property.isList = isList;
      if (isList) {
        const std::optional<PlyType> countType = plyType(reader.token(2));
        if (!countType || isFloatType(*countType)) {
          reader.fail("expected an integer type for the list length, found " + excerpt(reader.token(2)));
        }
        property.countType = *countType;
      }
      property.name = std::string(reader.token(isList ? 4 : 2));
      ply.elements.back().properties.push_back(std::move(property));
    } else {
      reader.fail("expected a PLY header line (format, element, property, comment, end_header), found " +
                  excerpt(reader.text()));
    }
  }
  if (!ended) reader.fail("the header has no 'end_header' line");
  if (format == Format::None) reader.fail("the header has no 'format' line");
  for (const PlyElement& element : ply.elements) {
    if (element.properties.empty() && element.count > 0) {
      ply.failInHeader(element, "element '" + element.name + "' has no properties");
    }
  }
  ply.binary = format != Format::Ascii;
  const bool fileIsLittle = format == Format::Little;
  const bool swap = fileIsLittle != (std::endian::native == std::endian::little);
  std::size_t pos = reader.endOffset();
  for (PlyElement& element : ply.elements) {
    const bool fixedRecords = ply.binary && std::none_of(element.properties.begin(), element.properties.end(),
                                                         [](const PlyProperty& property) { return property.isList; });
    if (!fixedRecords || element.count == 0 || element.name != deferral.element) continue;
    for (PlyProperty& property : element.properties) {
      property.deferred =
          std::find(deferral.properties.begin(), deferral.properties.end(), property.name) != deferral.properties.end();
    }
  }
  for (PlyElement& element : ply.elements) {
    if (element.count == 0) {
      prepareStorage(element, 0);  // an empty column per property, as for any other count
    } else if (ply.binary) {
      readBinaryElement(element, bytes, pos, swap, file);
    } else {
      readAsciiElement(element, reader);
    }
  }
  return ply;
}

// ---- OBJ ------------------------------------------------------------------------------------------------

ObjData parseObj(std::string_view text, const std::string& file) {
  ObjData obj;
  LineReader reader(text, file, {.commas = false, .comment = '#'});
  bool everyVertexColored = true;
  long long farthestIndex = -1;  // the largest index seen beyond the vertices read so far
  std::size_t farthestLine = 0;
  const auto indices = [&](std::size_t minimum, std::string_view what) {
    if (reader.size() < minimum + 1) {
      reader.fail("expected at least " + std::to_string(minimum) + " vertex indices after '" + std::string(what) +
                  "', found " + std::to_string(reader.size() - 1));
    }
    std::vector<int> result;
    result.reserve(reader.size() - 1);
    for (std::size_t t = 1; t < reader.size(); ++t) {
      const std::string_view token = reader.token(t);
      const std::string_view first = token.substr(0, token.find('/'));
      const std::optional<long long> k = toInteger(first);
      if (!k) reader.fail("expected a vertex index, found " + excerpt(token));
      const auto count = static_cast<long long>(obj.vertices.size());
      if (*k == 0) reader.fail("expected a vertex index, found 0 (OBJ indices are 1-based)");
      const long long index = *k > 0 ? *k - 1 : count + *k;
      if (index < 0) {
        reader.fail("relative index " + std::to_string(*k) + " points before the first vertex (" +
                    std::to_string(count) + " read so far)");
      }
      if (index >= count && index > farthestIndex) {
        farthestIndex = index;
        farthestLine = reader.line();
      }
      if (index > std::numeric_limits<int>::max()) reader.fail("vertex index " + std::to_string(*k) + " is too large");
      result.push_back(static_cast<int>(index));
    }
    return result;
  };
  while (reader.next()) {
    const std::string_view keyword = reader.token(0);
    if (keyword == "v") {
      reader.expectTokens(4, "v x y z");
      obj.vertices.push_back(reader.point(1, "the vertex"));
      bool colored = reader.size() >= 7;
      std::array<std::uint8_t, 3> color{};
      for (std::size_t c = 0; colored && c < 3; ++c) {
        const std::optional<double> v = toDouble(reader.token(4 + c));
        colored = v && *v >= 0 && *v <= 1;
        if (colored) color[c] = static_cast<std::uint8_t>(std::lround(*v * 255));
      }
      everyVertexColored = everyVertexColored && colored;
      if (everyVertexColored) obj.colors.push_back(color);
    } else if (keyword == "vn") {
      reader.expectTokens(4, "vn x y z");
      obj.normals.push_back(reader.point(1, "the normal"));
    } else if (keyword == "f") {
      obj.faces.push_back(indices(3, "f"));
    } else if (keyword == "l") {
      obj.polylines.push_back(indices(2, "l"));
      obj.polylineLines.push_back(reader.line());
    }
  }
  if (farthestIndex >= static_cast<long long>(obj.vertices.size())) {
    failAtLine(file, farthestLine,
               "vertex index " + std::to_string(farthestIndex + 1) + " is out of range: the file has " +
                   std::to_string(obj.vertices.size()) + " vertices");
  }
  if (!everyVertexColored) obj.colors.clear();
  return obj;
}

}  // namespace symskel::io::parsing
