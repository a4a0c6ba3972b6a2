#include "console.h"

#include <unistd.h>

#include <cctype>
#include <iostream>

namespace symskel::cli {

std::string oneLine(std::string_view message) {
  std::string line;
  line.reserve(message.size());
  bool pendingSpace = false;
  for (const char c : message) {
    if (c == '\n' || c == '\r' || c == '\t') {
      pendingSpace = !line.empty();
      continue;
    }
    if (pendingSpace && c != ' ') line += ' ';
    pendingSpace = false;
    line += c;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

namespace {

/// The length of the well-formed UTF-8 sequence of 2 to 4 bytes at `text[i]` (RFC 3629: no overlong forms, no
/// surrogates, nothing above U+10FFFF), or 0.
std::size_t utf8Length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  std::size_t length = 0;
  unsigned char low = 0x80;
  unsigned char high = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

void appendEscaped(std::string& out, unsigned char c) {
  static constexpr char kHex[] = "0123456789abcdef";
  out += "\\x";
  out += kHex[c >> 4];
  out += kHex[c & 0xF];
}

}  // namespace

std::string terminalSafe(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\n' && c != '\r' && c != '\t') || c == 0x7F) {
        appendEscaped(out, c);
      } else {
        out += static_cast<char>(c);
      }
      ++i;
      continue;
    }
    const std::size_t length = utf8Length(text, i);
    const bool c1 = length == 2 && c == 0xC2 && static_cast<unsigned char>(text[i + 1]) < 0xA0;  // U+0080–U+009F
    // The bidirectional controls (U+200E, U+200F, U+202A–U+202E, U+2066–U+2069) reorder what follows on screen:
    // a file name with U+202E shows its extension reversed.
    const auto second = length == 3 ? static_cast<unsigned char>(text[i + 1]) : 0;
    const auto third = length == 3 ? static_cast<unsigned char>(text[i + 2]) : 0;
    const bool bidi = length == 3 && c == 0xE2 &&
                      ((second == 0x80 && (third == 0x8E || third == 0x8F || (third >= 0xAA && third <= 0xAE))) ||
                       (second == 0x81 && third >= 0xA6 && third <= 0xA9));
    if (length == 0 || c1 || bidi) {
      const std::size_t bytes = length == 0 ? 1 : length;
      for (std::size_t k = 0; k < bytes; ++k) appendEscaped(out, static_cast<unsigned char>(text[i + k]));
      i += bytes;
      continue;
    }
    out.append(text.substr(i, length));
    i += length;
  }
  return out;
}

std::string shownName(std::string_view name) {
  std::string out;
  for (const char c : terminalSafe(name)) {
    if (c == '\n' || c == '\r' || c == '\t') {
      appendEscaped(out, static_cast<unsigned char>(c));
    } else {
      out += c;
    }
  }
  return out;
}

// A message's own line breaks are escaped, not joined with spaces: they come from the names and values it quotes
// (the messages themselves are one line), and "nl\x0afake.obj" is the file's name where "nl fake.obj" is not.
void printError(std::string_view message) { std::cerr << "symskel: error: " << shownName(message) << '\n'; }

void printHint(std::string_view message) { std::cerr << "symskel: hint: " << shownName(message) << '\n'; }
void printWarning(std::string_view message) { std::cerr << "symskel: warning: " << shownName(message) << '\n'; }

bool stderrIsTerminal() { return isatty(STDERR_FILENO) == 1; }

}  // namespace symskel::cli
