// A small command-line parser: `--name VALUE`, `--name=VALUE`, flags, repeatable options. No positional
// arguments: every input is named, so a command line reads the same in any order.
#pragma once

#include "symskel/core/error.h"

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace symskel::cli {

/// The command line is malformed: unknown option, missing value or required option, bad syntax. Exit code 2.
class UsageError : public symskel::Error {
 public:
  using Error::Error;
};

struct OptionSpec {
  std::string name;       ///< without the leading "--", e.g. "cloud"
  std::string valueName;  ///< e.g. "FILE"; empty for a flag that takes no value
  std::string help;       ///< one line
  bool required = false;
  bool repeatable = false;  ///< may be given several times (values kept in order)
};

class ParsedOptions {
 public:
  [[nodiscard]] bool has(std::string_view name) const;
  /// The value of an option given once; throws UsageError if it was not given.
  [[nodiscard]] const std::string& value(std::string_view name) const;
  [[nodiscard]] std::optional<std::string> optionalValue(std::string_view name) const;
  [[nodiscard]] std::string valueOr(std::string_view name, std::string_view fallback) const;
  /// Every value of a repeatable option, in command-line order (empty if not given).
  [[nodiscard]] std::vector<std::string> values(std::string_view name) const;

  void add(const std::string& name, std::string value);

 private:
  std::map<std::string, std::vector<std::string>, std::less<>> m_values;
};

/// Parses `arguments` (those after the command name) against `specs`; `--help`/`-h` is always accepted.
/// Throws UsageError naming `command` for anything else unknown or malformed. Required options are checked
/// separately (checkRequired) so that `--help` works without them.
[[nodiscard]] ParsedOptions parseOptions(std::span<const std::string> arguments, const std::vector<OptionSpec>& specs,
                                         std::string_view command);

/// Throws UsageError for the first required option of `specs` missing from `options`.
void checkRequired(const ParsedOptions& options, const std::vector<OptionSpec>& specs, std::string_view command);

/// The options as an aligned help table, one option per line.
[[nodiscard]] std::string formatOptions(const std::vector<OptionSpec>& specs);

}  // namespace symskel::cli
