// An environment variable set for the duration of a scope (a test, or the symskel processes a test starts, which
// inherit it), and restored afterwards: the value it had, or unset.
#pragma once

#include <cstdlib>
#include <optional>
#include <string>

namespace symskel::testing {

class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : m_name(name) {
    if (const char* old = std::getenv(name)) m_old = old;
    ::setenv(name, value, 1);
  }
  ~ScopedEnvironment() {
    if (m_old) {
      ::setenv(m_name, m_old->c_str(), 1);
    } else {
      ::unsetenv(m_name);
    }
  }
  ScopedEnvironment(const ScopedEnvironment&) = delete;
  ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

 private:
  const char* m_name;
  std::optional<std::string> m_old;
};

}  // namespace symskel::testing
