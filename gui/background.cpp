// Compiled without ThreadSanitizer's instrumentation in a TSan build (gui/CMakeLists.txt): the pool's copies of
// the two pointers below are then not taken for races with the GUI thread (see background.h).
#include "background.h"

#include <QtConcurrent>

// SYMSKEL_TSAN_MARKS: set by gui/CMakeLists.txt in a TSan build (this file itself is compiled without TSan).
#if defined(SYMSKEL_TSAN_MARKS)
#include <sanitizer/tsan_interface.h>
#endif

namespace symskel::gui::detail {

QFuture<void> startInPool(void (*run)(void*), void* state) { return QtConcurrent::run(run, state); }

#if defined(SYMSKEL_TSAN_MARKS)
void handOff(const void* key) { __tsan_release(const_cast<void*>(key)); }
void takeOver(const void* key) { __tsan_acquire(const_cast<void*>(key)); }
#else
void handOff(const void*) {}
void takeOver(const void*) {}
#endif

}  // namespace symskel::gui::detail
