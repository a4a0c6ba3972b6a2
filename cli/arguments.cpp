#include "arguments.h"

#include <algorithm>
#include <sstream>

namespace symskel::cli {

bool ParsedOptions::has(std::string_view name) const { return m_values.find(name) != m_values.end(); }

const std::string& ParsedOptions::value(std::string_view name) const {
  const auto it = m_values.find(name);
  if (it == m_values.end() || it->second.empty()) throw UsageError("missing option --" + std::string(name));
  return it->second.back();
}

std::optional<std::string> ParsedOptions::optionalValue(std::string_view name) const {
  if (!has(name)) return std::nullopt;
  return value(name);
}

std::string ParsedOptions::valueOr(std::string_view name, std::string_view fallback) const {
  return has(name) ? value(name) : std::string(fallback);
}

std::vector<std::string> ParsedOptions::values(std::string_view name) const {
  const auto it = m_values.find(name);
  return it == m_values.end() ? std::vector<std::string>{} : it->second;
}

void ParsedOptions::add(const std::string& name, std::string value) { m_values[name].push_back(std::move(value)); }

ParsedOptions parseOptions(std::span<const std::string> arguments, const std::vector<OptionSpec>& specs,
                           std::string_view command) {
  const std::string context = "symskel " + std::string(command);
  ParsedOptions options;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    if (argument == "--help" || argument == "-h") {
      options.add("help", "");
      continue;
    }
    if (argument.size() < 3 || argument.compare(0, 2, "--") != 0) {
      throw UsageError("unexpected argument '" + argument + "' for '" + context + "' (every input is an option, " +
                       "see '" + context + " --help')");
    }
    const std::size_t equals = argument.find('=');
    const std::string name = argument.substr(2, equals == std::string::npos ? std::string::npos : equals - 2);
    const auto spec = std::find_if(specs.begin(), specs.end(), [&](const OptionSpec& s) { return s.name == name; });
    if (spec == specs.end()) {
      throw UsageError("unknown option '--" + name + "' for '" + context + "' (see '" + context + " --help')");
    }
    if (!spec->repeatable && options.has(name)) throw UsageError("option --" + name + " given more than once");
    if (spec->valueName.empty()) {
      if (equals != std::string::npos) throw UsageError("option --" + name + " takes no value");
      options.add(name, "");
      continue;
    }
    if (equals != std::string::npos) {
      options.add(name, argument.substr(equals + 1));
    } else if (i + 1 < arguments.size()) {
      // "--out --quiet": the value forgotten, the next option taken for it (and a file of that name written).
      const std::string& next = arguments[i + 1];
      if (next.compare(0, 2, "--") == 0) {
        throw UsageError("option --" + name + " needs a value (" + spec->valueName + "), found the option '" + next +
                         "' (a value that starts with '--' is given as --" + name + "=" + next + ")");
      }
      options.add(name, arguments[++i]);
    } else {
      throw UsageError("option --" + name + " needs a value (" + spec->valueName + ")");
    }
  }
  return options;
}

void checkRequired(const ParsedOptions& options, const std::vector<OptionSpec>& specs, std::string_view command) {
  for (const OptionSpec& spec : specs) {
    if (spec.required && !options.has(spec.name)) {
      throw UsageError("missing required option --" + spec.name + " " + spec.valueName + " (see 'symskel " +
                       std::string(command) + " --help')");
    }
  }
}

std::string formatOptions(const std::vector<OptionSpec>& specs) {
  std::vector<std::string> left;
  std::size_t width = 0;
  for (const OptionSpec& spec : specs) {
    std::string text = "--" + spec.name;
    if (!spec.valueName.empty()) text += " " + spec.valueName;
    width = std::max(width, text.size());
    left.push_back(std::move(text));
  }
  std::ostringstream out;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    out << "  " << left[i] << std::string(width - left[i].size() + 2, ' ') << specs[i].help;
    if (specs[i].required) out << " (required)";
    if (specs[i].repeatable) out << " (repeatable)";
    out << '\n';
  }
  return out.str();
}

}  // namespace symskel::cli
