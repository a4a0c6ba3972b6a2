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
#include <sstream>
#include <string>
#include <thread>
#include <vector>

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

/// The value of `key` in a memory.stat file ("key value" lines), 0 when absent.
std::uint64_t statValue(const std::string& path, std::string_view key) {
  std::ifstream file(path);
  std::string name;
  std::uint64_t value = 0;
  while (file >> name >> value) {
    if (name == key) return value;
  }
  return 0;
}

/// The room under a cgroup's limit: the limit less its usage, but for the inactive file cache in it (`statKey` of
/// memory.stat), which the kernel reclaims before it runs out (the usage counts the input file just read).
std::optional<std::uint64_t> cgroupRoom(const std::string& limitPath, const std::string& usagePath,
                                        const std::string& statPath = {}, std::string_view statKey = {}) {
  const std::optional<std::uint64_t> limit = readNumber(limitPath.c_str());
  std::optional<std::uint64_t> usage = readNumber(usagePath.c_str());
  // cgroup v1 reports "no limit" as a huge number (about 2^63): no room worth reporting then.
  if (!limit || !usage || *limit >= (std::uint64_t{1} << 60)) return std::nullopt;
  if (!statPath.empty()) *usage -= std::min(*usage, statValue(statPath, statKey));
  return *limit > *usage ? *limit - *usage : core::kNoMemoryLeft;
}

std::vector<std::string> splitOn(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

/// A field of /proc/self/mountinfo as the path it names: space, tab, newline and backslash are written there as
/// \040, \011, \012 and \134 (/proc/self/cgroup prints its paths as they are).
std::string unescapeMountField(const std::string& field) {
  std::string out;
  for (std::size_t i = 0; i < field.size(); ++i) {
    const auto octal = [&](std::size_t k) { return k < field.size() && field[k] >= '0' && field[k] <= '7'; };
    if (field[i] == '\\' && octal(i + 1) && octal(i + 2) && octal(i + 3)) {
      out += static_cast<char>((field[i + 1] - '0') * 64 + (field[i + 2] - '0') * 8 + (field[i + 3] - '0'));
      i += 3;
    } else {
      out += field[i];
    }
  }
  return out;
}

std::string readText(const char* path) {
  std::ifstream file(path);
  std::string text;
  for (std::string line; std::getline(file, line);) text += line + '\n';
  return text;
}

}  // namespace

std::vector<std::string> memoryCgroupFolders(std::string_view cgroupFile, std::string_view mountinfoFile, bool v2) {
  std::string path;
  std::istringstream groups{std::string(cgroupFile)};
  for (std::string line; std::getline(groups, line);) {
    // "hierarchy-ID:controller-list:path"; v2 has the ID 0 and no controllers.
    const std::size_t first = line.find(':');
    const std::size_t second = first == std::string::npos ? first : line.find(':', first + 1);
    if (second == std::string::npos) continue;
    const std::string controllers = line.substr(first + 1, second - first - 1);
    bool match = v2 && line.compare(0, first, "0") == 0 && controllers.empty();
    for (const std::string& c : splitOn(controllers, ',')) match = match || (!v2 && c == "memory");
    if (match) {
      path = line.substr(second + 1);
      break;
    }
  }
  if (path.empty() || path.front() != '/') return {};
  std::istringstream mounts{std::string(mountinfoFile)};
  for (std::string line; std::getline(mounts, line);) {
    // "ID PARENT MAJOR:MINOR ROOT MOUNT-POINT OPTIONS [OPTIONAL...] - FSTYPE SOURCE SUPER-OPTIONS"
    const std::vector<std::string> fields = splitOn(line, ' ');
    const auto dash = std::find(fields.begin(), fields.end(), "-");
    if (fields.size() < 5 || dash == fields.end() || fields.end() - dash < 4) continue;
    const std::string& type = *(dash + 1);
    bool memory = false;
    for (const std::string& option : splitOn(*(dash + 3), ',')) memory = memory || option == "memory";
    if (v2 ? type != "cgroup2" : (type != "cgroup" || !memory)) continue;
    const std::string root = unescapeMountField(fields[3]);
    std::string mountPoint = unescapeMountField(fields[4]);
    while (mountPoint.size() > 1 && mountPoint.back() == '/') mountPoint.pop_back();
    // The process's path is relative to the hierarchy's root; the mount shows the part below `root`.
    std::string relative = path;
    if (root != "/") {
      if (path.compare(0, root.size(), root) != 0 || (path.size() > root.size() && path[root.size()] != '/')) continue;
      relative = path.substr(root.size());
    }
    std::vector<std::string> folders;
    std::string folder = mountPoint + (relative == "/" ? "" : relative);
    while (true) {
      folders.push_back(folder);
      if (folder.size() <= mountPoint.size()) break;
      folder.resize(std::max(folder.rfind('/'), mountPoint.size()));
    }
    return folders;
  }
  return {};
}

namespace {

/// The least room under the memory limits of this process's cgroups (v2 memory.max − memory.current, v1
/// memory.limit_in_bytes − memory.usage_in_bytes, less the reclaimable file cache; the process's own group and its
/// ancestors), and of the
/// hierarchies' roots where a container mounts its own group there.
std::optional<std::uint64_t> cgroupsRoom() {
  std::optional<std::uint64_t> room;
  auto lower = [&](std::optional<std::uint64_t> more) {
    if (more) room = room ? std::min(*room, *more) : *more;
  };
  const std::string cgroupFile = readText("/proc/self/cgroup");
  const std::string mountinfoFile = readText("/proc/self/mountinfo");
  for (const std::string& folder : memoryCgroupFolders(cgroupFile, mountinfoFile, true)) {
    lower(cgroupRoom(folder + "/memory.max", folder + "/memory.current", folder + "/memory.stat", "inactive_file"));
  }
  for (const std::string& folder : memoryCgroupFolders(cgroupFile, mountinfoFile, false)) {
    lower(cgroupRoom(folder + "/memory.limit_in_bytes", folder + "/memory.usage_in_bytes", folder + "/memory.stat",
                     "total_inactive_file"));
  }
  lower(cgroupRoom("/sys/fs/cgroup/memory.max", "/sys/fs/cgroup/memory.current", "/sys/fs/cgroup/memory.stat",
                   "inactive_file"));
  lower(cgroupRoom("/sys/fs/cgroup/memory/memory.limit_in_bytes", "/sys/fs/cgroup/memory/memory.usage_in_bytes",
                   "/sys/fs/cgroup/memory/memory.stat", "total_inactive_file"));
  return room;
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
  lower(cgroupsRoom());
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
