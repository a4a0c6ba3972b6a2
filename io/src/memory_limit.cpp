#include "symskel/io/memory_limit.h"

#include "symskel/core/error.h"
#include "symskel/core/memory.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#if defined(__GLIBC__)
#include <malloc.h>
#endif
#include <optional>
#include <string>
#include <thread>

#include <sys/resource.h>
#include <unistd.h>

namespace symskel::io {

namespace {

/// The first number of a file such as memory.max ("max" or unreadable: none).
std::optional<std::uint64_t> readNumber(const char* path) {
  std::ifstream file(path);
  std::string text;
  if (!(file >> text)) return std::nullopt;
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<std::uint64_t> memAvailable() {
  std::ifstream file("/proc/meminfo");
  std::string key;
  std::uint64_t kilobytes = 0;
  std::string unit;
  while (file >> key >> kilobytes >> unit) {
    if (key == "MemAvailable:") return kilobytes * 1024;
  }
  return std::nullopt;
}

std::optional<std::uint64_t> cgroupRoom(const char* limitPath, const char* usagePath) {
  const std::optional<std::uint64_t> limit = readNumber(limitPath);
  const std::optional<std::uint64_t> usage = readNumber(usagePath);
  // cgroup v1 reports "no limit" as a huge number (about 2^63): no room worth reporting then.
  if (!limit || !usage || *limit >= (std::uint64_t{1} << 60)) return std::nullopt;
  return *limit > *usage ? *limit - *usage : core::kNoMemoryLeft;
}

/// The room left under the address-space limit (RLIMIT_AS, `ulimit -v`): the limit less the process's virtual size
/// now, less what each thread still to be started reserves (its stack and the C library's arena for it, some
/// 72 MB a thread; as many threads as cores, this one among them): an allocation beyond that fails however
/// much memory the machine has.
std::optional<std::uint64_t> addressSpaceRoom() {
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return std::nullopt;
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  if (!(statm >> pages)) pages = 0;
  const std::uint64_t used = pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
  // Threads that exist already are in the virtual size; only those still to come (the parallel regions' workers,
  // one per core) are reserved for.
  unsigned threads = 1;
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("Threads:", 0) == 0) {
      threads = static_cast<unsigned>(std::max(1L, std::strtol(line.c_str() + 8, nullptr, 10)));
      break;
    }
  }
  const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
  const unsigned toCome = cores > threads ? cores - threads : 0;  // a parallel region's team: this thread + workers
  const std::uint64_t perThread = std::uint64_t{72} << 20;
  const std::uint64_t reserved = used + perThread * toCome;
  const auto cap = static_cast<std::uint64_t>(limit.rlim_cur);
  return cap > reserved ? cap - reserved : core::kNoMemoryLeft;
}

}  // namespace

std::uint64_t parseMemorySize(std::string_view text, std::string_view what) {
  auto bad = [&]() -> std::uint64_t {
    throw ParameterError(std::string(what) + ": expected a memory size such as 4G, 512M or a byte count, got '" +
                         std::string(text.substr(0, 40)) + "'");
  };
  std::string_view rest = text;
  while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.back()))) rest.remove_suffix(1);
  while (!rest.empty() && std::isspace(static_cast<unsigned char>(rest.front()))) rest.remove_prefix(1);
  double value = 0;
  const auto [end, error] = std::from_chars(rest.data(), rest.data() + rest.size(), value);
  if (error != std::errc{} || !(value >= 0) || !std::isfinite(value)) return bad();
  std::string suffix(end, rest.data() + rest.size());
  std::transform(suffix.begin(), suffix.end(), suffix.begin(), [](unsigned char c) { return std::toupper(c); });
  if (suffix.size() > 1 && (suffix.ends_with("IB"))) suffix.resize(suffix.size() - 2);
  if (suffix.size() > 1 && suffix.back() == 'B') suffix.pop_back();
  double factor = 1;
  if (suffix == "K") {
    factor = 1024.0;
  } else if (suffix == "M") {
    factor = 1024.0 * 1024;
  } else if (suffix == "G") {
    factor = 1024.0 * 1024 * 1024;
  } else if (suffix == "T") {
    factor = 1024.0 * 1024 * 1024 * 1024;
  } else if (!suffix.empty() && suffix != "B") {
    return bad();
  }
  const double bytes = value * factor;
  if (bytes > 1e18) {
    throw ParameterError(std::string(what) + ": " + std::string(text.substr(0, 40)) +
                         " is more memory than any machine has (at most 1e18 bytes, about 888P)");
  }
  if (bytes < 1) return bad();
  return static_cast<std::uint64_t>(bytes);
}

std::uint64_t availableMemory() {
  std::uint64_t available = memAvailable().value_or(0);
  auto lower = [&](std::optional<std::uint64_t> room) {
    if (room) available = available == 0 ? *room : std::min(available, *room);
  };
  lower(cgroupRoom("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory.current"));
  lower(cgroupRoom("/sys/fs/cgroup/memory/memory.limit_in_bytes", "/sys/fs/cgroup/memory/memory.usage_in_bytes"));
  lower(addressSpaceRoom());
  if (const char* limit = std::getenv("SYMSKEL_MEMORY_LIMIT"); limit != nullptr && *limit != '\0') {
    lower(parseMemorySize(limit, "SYMSKEL_MEMORY_LIMIT"));
  }
  return available;
}

void checkLoadMemory(std::string_view file, std::uint64_t fileBytes, double bytesPerFileByte, std::uint64_t limit) {
  const double need = static_cast<double>(fileBytes) * bytesPerFileByte;
  if (limit == 0 || need <= static_cast<double>(limit)) return;
  throw InputError(std::string(file) + ": loading this " + core::formatBytes(fileBytes) + " file needs about " +
                   core::formatBytes(static_cast<std::uint64_t>(need)) + " of memory, " + core::availableText(limit));
}

void reuseFreedMemory() {
#if defined(__GLIBC__)
  constexpr int kKeep = 64 << 20;
  mallopt(M_MMAP_THRESHOLD, kKeep);      // blocks below this come from the heap (this also fixes the threshold)
  mallopt(M_TRIM_THRESHOLD, 4 * kKeep);  // free memory at the heap's top is returned beyond this
#endif
}

}  // namespace symskel::io
