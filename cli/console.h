// Exit codes and the one-line error format shared by every command.
#pragma once

#include <string>
#include <string_view>

namespace symskel::cli {

// The process exit codes of `symskel` (docs/cli.md: "Exit codes").
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;      ///< output error or anything unexpected
inline constexpr int kExitUsage = 2;        ///< bad command line or parameter (UsageError, ParameterError)
inline constexpr int kExitInput = 3;        ///< unusable input (InputError)
inline constexpr int kExitCancelled = 130;  ///< interrupted (Ctrl-C), nothing written; 128 + SIGINT as shells say

/// `message` on one line: line breaks and tabs become spaces, runs of them collapse.
[[nodiscard]] std::string oneLine(std::string_view message);

/// `text` safe to print on a terminal: every byte that is not printable text, that is C0 controls (but for line
/// breaks and tabs, which shownName() escapes too), DEL, the C1 controls U+0080–U+009F (the 8-bit CSI 0x9b
/// among them), the bidirectional controls (U+200E/F, U+202A–U+202E, U+2066–U+2069) and bytes that are not
/// well-formed UTF-8, becomes \xNN (a backslash itself stays as it is).
/// Valid UTF-8 text (é, ≥, →) is kept. Applied (through shownName) to every message printError, printHint and
/// printWarning print, so
/// file names, excerpts, JSON strings and arguments in them cannot move the cursor or retitle the terminal.
[[nodiscard]] std::string terminalSafe(std::string_view text);

/// A file name (or any one-line value) for a summary line: terminalSafe, and its line breaks and tabs as \xNN too,
/// so that a name holding "\nwrote other.json" cannot print a line of its own.
[[nodiscard]] std::string shownName(std::string_view name);

/// "symskel: error: MESSAGE" on stderr, one line: shownName (its line breaks and tabs as \xNN).
void printError(std::string_view message);
/// "symskel: hint: MESSAGE" on stderr, one line, as printError.
void printHint(std::string_view message);
/// "symskel: warning: MESSAGE" on stderr, one line, as printError.
void printWarning(std::string_view message);

[[nodiscard]] bool stderrIsTerminal();

}  // namespace symskel::cli
