// An allocator whose addresses follow the order of allocation, for CGAL's containers in skeleton_mcf.cpp.
//
// CGAL's mean curvature flow keeps the edges it will collapse in a std::set of Polyhedron_3 handles, which are
// pointers: the order it collapses them in is the order of their addresses. With the heap's allocator those
// depend on what the process allocated and freed before, so the same mesh gave a different skeleton from call to
// call and from run to run (285-323 nodes, 3-6 junctions on the bundled elephant). Inside an OrderedArenaScope every
// allocation through OrderedAllocator comes from one contiguous reserved range, at increasing addresses, so the
// order of the addresses is the order of the allocations, which the flow makes the same for the same input.
//
// The allocator is stateless (CGAL default-constructs it), so the scope is found through a thread-local pointer:
// this translation unit's only state, set and restored by the scope. Outside a scope, and once a scope's range is
// used up, allocations go to std::allocator (correct, only the order is then the heap's). Freed memory is not
// reused within a scope; the range is returned when the scope ends.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <vector>

namespace symskel::core::ordered_arena {

struct Range {
  char* base = nullptr;
  std::size_t capacity = 0;
  std::size_t used = 0;
  std::size_t live = 0;      // allocations not yet freed
  std::size_t overflow = 0;  // allocations the range had no room for (given to std::allocator)
  [[nodiscard]] bool owns(const void* p) const {
    const char* c = static_cast<const char*>(p);
    return base != nullptr && c >= base && c < base + capacity;
  }
};

struct ThreadState {
  Range* current = nullptr;
  std::vector<Range*> retired;  // ranges whose scope ended with allocations alive (never seen; kept mapped)
};

inline ThreadState& threadState() {
  thread_local ThreadState state;
  return state;
}

/// Reserves `capacity` bytes of address space (not memory: pages are committed as they are touched) and makes this
/// thread's OrderedAllocator draw from them until the scope ends. A reservation the system refuses, or a scope
/// inside another, leaves the allocations where they were; `reserved()` says whether this scope took them.
class OrderedArenaScope {
 public:
  explicit OrderedArenaScope(std::size_t capacity) {
    if (threadState().current != nullptr) return;
    void* base = mmap(nullptr, capacity, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (base != MAP_FAILED) {
      range_ = new Range{static_cast<char*>(base), capacity, 0, 0};
      threadState().current = range_;
    }
  }
  ~OrderedArenaScope() {
    if (range_ == nullptr) return;
    threadState().current = nullptr;
    if (range_->live == 0) {
      munmap(range_->base, range_->capacity);
      delete range_;
    } else {
      threadState().retired.push_back(range_);  // its blocks may still be freed: they must stay readable
    }
  }
  OrderedArenaScope(const OrderedArenaScope&) = delete;
  OrderedArenaScope& operator=(const OrderedArenaScope&) = delete;

  [[nodiscard]] bool reserved() const { return range_ != nullptr; }
  /// Bytes handed out so far, freed ones included.
  [[nodiscard]] std::size_t used() const { return range_ == nullptr ? 0 : range_->used; }
  /// Every allocation so far came from the range, in order.
  [[nodiscard]] bool ordered() const { return range_ != nullptr && range_->overflow == 0; }

 private:
  Range* range_ = nullptr;
};

template <class T>
struct OrderedAllocator {
  using value_type = T;
  OrderedAllocator() = default;
  template <class U>
  OrderedAllocator(const OrderedAllocator<U>&) {}  // NOLINT: converting, as std::allocator
  template <class U>
  struct rebind {
    using other = OrderedAllocator<U>;
  };

  T* allocate(std::size_t n) {
    if (Range* range = threadState().current; range != nullptr && n > 0 && n <= range->capacity / sizeof(T)) {
      constexpr std::size_t align = alignof(T) > alignof(std::max_align_t) ? alignof(T) : alignof(std::max_align_t);
      const std::size_t offset = (range->used + align - 1) & ~(align - 1);
      const std::size_t bytes = n * sizeof(T);
      if (offset < range->capacity && bytes <= range->capacity - offset) {
        range->used = offset + bytes;
        ++range->live;
        return reinterpret_cast<T*>(range->base + offset);
      }
    }
    if (Range* range = threadState().current; range != nullptr && n > 0) ++range->overflow;
    return std::allocator<T>().allocate(n);
  }

  /// On the thread that allocated `p` (CGAL's flow runs on one): another thread's ranges are not searched.
  void deallocate(T* p, std::size_t n) {
    ThreadState& state = threadState();
    if (state.current != nullptr && state.current->owns(p)) {
      --state.current->live;
      return;
    }
    for (Range* range : state.retired) {
      if (range->owns(p)) {
        --range->live;
        return;
      }
    }
    std::allocator<T>().deallocate(p, n);
  }

  friend bool operator==(const OrderedAllocator&, const OrderedAllocator&) { return true; }
};

}  // namespace symskel::core::ordered_arena
