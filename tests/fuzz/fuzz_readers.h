// The readers under fuzzing (scripts/fuzz.sh) and under the regression test of the inputs the fuzzers found
// (fuzz_regression_test.cpp): one entry per fuzz target, each parsing the bytes of a file in memory in every way
// SymSkel reads that format.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace symskel::fuzz {

struct FuzzReader {
  std::string name;  ///< the fuzz target (tests/fuzz/corpus/<name>, tests/fuzz/regressions/<name>)
  std::string file;  ///< the name the input is read under: its extension selects the format
  /// Each parses the input as `file`, returning when it accepts it and throwing a symskel::Error when it refuses
  /// it. The first is the format's main reader; the others read the same bytes for another purpose (a PLY as a
  /// skeleton, the `synthesized` column of a completed scan, ...).
  std::vector<std::function<void(std::string_view bytes, const std::string& file)>> parses;
};

/// What the parses of one input did.
struct FuzzOutcome {
  bool accepted = false;            ///< the main parse accepted the input
  std::vector<std::string> errors;  ///< the messages of the parses that refused it, the main one first if it did
};

/// Every reader of symskel::io (the session reader of the studio is in session_reader.h: it needs Qt).
[[nodiscard]] const std::vector<FuzzReader>& ioReaders();
/// The reader called `name` in ioReaders(), or nullptr.
[[nodiscard]] const FuzzReader* findIoReader(std::string_view name);

/// Thrown by runReader when a refusal's message breaks the contract of symskel::Error: one line, naming the file.
class BadMessage : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Runs every parse of `reader` on `bytes`. A symskel::Error is a refusal, and its message is checked (BadMessage);
/// any other exception propagates. A fuzz target lets both end the process, which libFuzzer reports as a crash.
[[nodiscard]] FuzzOutcome runReader(const FuzzReader& reader, std::string_view bytes);

/// The inputs of the readers of ground-truth and surface-map files carry the point count (and node count) their
/// reader is given as a first line `N [M]`, N and M at most kMaxCount; nothing if the line does not hold them.
inline constexpr long long kMaxCount = 4096;
struct CountedInput {
  long long points = 0;
  long long nodes = 0;
  std::string_view file;  ///< the rest: the file's bytes
};
[[nodiscard]] bool splitCountLine(std::string_view bytes, CountedInput& input);

}  // namespace symskel::fuzz
