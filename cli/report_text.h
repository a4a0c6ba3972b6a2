// Text that the reporting commands (bench, sweep, eval) share: list options, numbers in tables, CSV fields, the
// TOSCA shapes the README's tables name.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace symskel::cli {

/// The non-empty items of a comma-separated option value ("0,0.5,,1" -> {"0", "0.5", "1"}).
[[nodiscard]] std::vector<std::string> splitList(const std::string& text);

/// `value` with `decimals` digits after the point (printf's %.*f: the same in every locale).
[[nodiscard]] std::string fixed(double value, int decimals = 3);

/// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break (RFC 4180).
[[nodiscard]] std::string csvField(const std::string& text);

/// The four TOSCA shapes whose skeletons the tests and benchmarks know (the first real benchmark).
[[nodiscard]] const std::vector<std::string>& toscaShapes();

}  // namespace symskel::cli
