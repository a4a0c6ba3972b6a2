// How much memory this process may use, for core::Pipeline::setMemoryLimit and the readers' size check: an input
// too large is then refused with a message instead of the kernel killing the process without one.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace symskel::io {

/// The memory available to this process in bytes: MemAvailable of /proc/meminfo, lowered by the cgroup's limit
/// (cgroup v2 memory.max − memory.current, or v1 memory.limit_in_bytes − memory.usage_in_bytes, the least over
/// the process's own group, found through /proc/self/cgroup and /proc/self/mountinfo, and its ancestors), by the room
/// under the address-space limit (RLIMIT_AS, `ulimit -v`: the limit less the virtual size and some 72 MB a thread for
/// stacks and arenas) and by $SYMSKEL_MEMORY_LIMIT (see parseMemorySize) when set; 0 when nothing is known (no
/// limit is applied then).
/// Throws ParameterError for a malformed $SYMSKEL_MEMORY_LIMIT.
[[nodiscard]] std::uint64_t availableMemory();

/// The folders of this process's memory cgroup and of each of its ancestors up to the hierarchy's mount point
/// (innermost first), for cgroup v2 (`v2`) or v1's memory controller, from the texts of /proc/self/cgroup and
/// /proc/self/mountinfo: a limit on any of them bounds the process. Empty when the group or its mount is not found.
[[nodiscard]] std::vector<std::string> memoryCgroupFolders(std::string_view cgroupFile, std::string_view mountinfoFile,
                                                           bool v2);

/// "4G", "512M", "64k", "1.5G" or plain bytes (K, M, G, T: powers of 1024; a trailing "B"/"iB" is allowed).
/// Throws ParameterError naming `what` for anything else.
[[nodiscard]] std::uint64_t parseMemorySize(std::string_view text, std::string_view what);

/// Throws InputError "FILE: loading this N MB file needs about X of memory, Y available" when reading
/// `fileBytes` bytes into points (`bytesPerFileByte` × the file, the text or binary data held once and the
/// points decoded from it) would not fit in `limit` (0: no limit).
void checkLoadMemory(std::string_view file, std::uint64_t fileBytes, double bytesPerFileByte, std::uint64_t limit);

/// Process set-up for the executables (symskel, symskel-studio; call once at start): the C library keeps freed
/// blocks of up to 64 MB for reuse instead of handing each one back to the kernel. glibc returns blocks above
/// 128 KB at once, and the next stage's allocations then fault the same pages in again (a tenth of the spectral
/// stage at 2,000 samples).
/// Blocks above 64 MB (the large inputs' arrays) are still returned when freed.
void reuseFreedMemory();

}  // namespace symskel::io
