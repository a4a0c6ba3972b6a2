// What a SymSkel executable says about itself (`symskel --version`, the studio's About box).
#pragma once

#include <string_view>

namespace symskel {

/// The release: CMake's project VERSION, e.g. "0.1.0".
[[nodiscard]] std::string_view version();

/// The git commit the executable was built from: the short hash, with "-dirty" when tracked files differed from
/// it; "unknown" when it was not built from a git checkout. Refreshed at every build.
[[nodiscard]] std::string_view gitRevision();

/// The paper SymSkel implements, one line of plain text: authors, "title", journal volume(issue), year.
[[nodiscard]] std::string_view paperReference();

}  // namespace symskel
