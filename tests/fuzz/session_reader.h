// The studio's session reader (gui/session_file.h) as a FuzzReader: it needs Qt Core, so it is kept apart from
// the readers of symskel::io.
#pragma once

#include "fuzz_readers.h"

namespace symskel::fuzz {

[[nodiscard]] const FuzzReader& sessionReader();

}  // namespace symskel::fuzz
