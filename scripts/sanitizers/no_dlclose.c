/* Preloaded into the tests of scripts/sanitize.sh address: dlclose() does nothing, so that the libraries the
 * studio loads at run time (Mesa's GL driver, through GLX) stay mapped until LeakSanitizer's check at exit.
 * Unloaded, their allocations are reported as leaks with stacks that cannot be symbolised (or are attributed to
 * whatever library is mapped at that address later) and cannot be suppressed narrowly; kept, LSan sees that they
 * are still reachable from the library's globals (measured 2026-12-17: 29 such reports in the studio's tests
 * before, none after). */
int dlclose(void* handle) {
  (void)handle;
  return 0;
}
