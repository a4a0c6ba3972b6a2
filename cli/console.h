// Exit codes and the one-line error format shared by every command.
#pragma once

#include <string>
#include <string_view>

namespace symskel::cli {

// The process exit codes of `symskel` (README: "Exit codes").
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;      ///< output error or anything unexpected
inline constexpr int kExitUsage = 2;        ///< bad command line or parameter (UsageError, ParameterError)
inline constexpr int kExitInput = 3;        ///< unusable input (InputError)
inline constexpr int kExitCancelled = 130;  ///< interrupted (Ctrl-C), nothing written; 128 + SIGINT as shells say

/// `message` on one line: line breaks and tabs become spaces, runs of them collapse.
[[nodiscard]] std::string oneLine(std::string_view message);

/// "symskel: error: MESSAGE" on stderr, one line.
void printError(std::string_view message);
/// "symskel: hint: MESSAGE" on stderr, one line.
void printHint(std::string_view message);
/// "symskel: warning: MESSAGE" on stderr, one line.
void printWarning(std::string_view message);

[[nodiscard]] bool stderrIsTerminal();

}  // namespace symskel::cli
