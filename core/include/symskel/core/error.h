// Errors thrown by SymSkel. Bad input and I/O failures are exceptions with a message a user can act on;
// cancellation and non-convergence are reported as a status in the stage results instead.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace symskel {

/// Base of every exception SymSkel throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The input (a file, a skeleton, a parameter value) cannot be used: unreadable, malformed or degenerate.
/// The message names the file and place where known and says what was expected. The CLI exits with code 3.
class InputError : public Error {
 public:
  using Error::Error;
};

/// A parameter name or value given by the user is invalid (unknown name, out of range). CLI exit code 2.
class ParameterError : public Error {
 public:
  using Error::Error;
};

/// Writing an output failed (disk full, permission, refusing to overwrite an input). CLI exit code 1.
class OutputError : public Error {
 public:
  using Error::Error;
};

/// User text (a name, a value, a file's token) for a message: quoted, at most 40 bytes (then "..."), C0 controls
/// and DEL shown as \xNN, so that the message stays one line and says which byte it was.
[[nodiscard]] inline std::string quotedExcerpt(std::string_view text) {
  constexpr std::size_t kMax = 40;
  constexpr std::string_view kHex = "0123456789abcdef";
  std::string shown;
  for (const char c : text.substr(0, kMax)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) {
      shown += "\\x";
      shown += kHex[byte >> 4];
      shown += kHex[byte & 0xf];
    } else {
      shown += c;
    }
  }
  return "'" + shown + (text.size() > kMax ? "...'" : "'");
}

}  // namespace symskel
