// The libFuzzer entry point of every fuzz target: each executable (CMakeLists.txt builds one per reader,
// scripts/fuzz.sh runs them) links this object and defines kFuzzReader, the reader it fuzzes. A crash, a sanitizer
// report, an exception other than symskel::Error or a message that breaks its contract (runReader) ends the process,
// and libFuzzer keeps the input.
#include "fuzz_readers.h"
#include "session_reader.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

extern const char* const kFuzzReader;

namespace {

const symskel::fuzz::FuzzReader& target() {
  static const symskel::fuzz::FuzzReader* reader = [] {
    const std::string_view name = kFuzzReader;
    if (name == symskel::fuzz::sessionReader().name) return &symskel::fuzz::sessionReader();
    return symskel::fuzz::findIoReader(name);
  }();
  if (reader == nullptr) {
    std::fprintf(stderr, "fuzz target: no reader called '%s'\n", kFuzzReader);
    std::abort();
  }
  return *reader;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static_cast<void>(symskel::fuzz::runReader(target(), {reinterpret_cast<const char*>(data), size}));
  return 0;
}
