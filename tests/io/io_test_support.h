// Helpers for the io tests: a temporary folder per test, and the message of an expected InputError.
#pragma once

#include "symskel/core/error.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <string_view>

namespace symskel::io::testing {

inline std::filesystem::path sharedData(const std::string& relative) {
  return std::filesystem::path(SYMSKEL_SHARED_DATA) / relative;
}

/// Skips the test when the shared data folder (../shared/data beside the checkout) is absent, as the README says.
#define SKIP_WITHOUT_SHARED_DATA() \
  if (!std::filesystem::is_directory(SYMSKEL_SHARED_DATA)) GTEST_SKIP() << "no " << SYMSKEL_SHARED_DATA << " here"

inline std::filesystem::path testData(const std::string& relative) {
  return std::filesystem::path(SYMSKEL_TEST_DATA) / "io" / relative;
}

/// A fresh folder under the system's temporary folder, removed with its contents at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::random_device entropy;
    m_path = std::filesystem::temp_directory_path() / ("symskel-io-" + std::string(test->test_suite_name()) + "-" +
                                                       test->name() + "-" + std::to_string(entropy()));
    std::filesystem::create_directories(m_path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  [[nodiscard]] const std::filesystem::path& path() const { return m_path; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

  /// Writes `bytes` to `name` in the folder and returns its path.
  std::filesystem::path write(const std::string& name, std::string_view bytes) const {
    const std::filesystem::path file = m_path / name;
    std::ofstream out(file, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return file;
  }

  /// Number of entries in the folder.
  [[nodiscard]] std::size_t entries() const {
    return static_cast<std::size_t>(
        std::distance(std::filesystem::directory_iterator(m_path), std::filesystem::directory_iterator()));
  }

 private:
  std::filesystem::path m_path;
};

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// The message of the InputError that `f` throws (a test failure if it throws nothing or something else). The
/// message must be one line.
template <class F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected an InputError, got: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected an InputError, nothing was thrown";
  return {};
}

/// Binary helpers for hand-made binary files.
template <class T>
void appendBytes(std::string& bytes, T value, bool bigEndian = false) {
  std::string raw(reinterpret_cast<const char*>(&value), sizeof(T));
  if (bigEndian) std::reverse(raw.begin(), raw.end());
  bytes += raw;
}

}  // namespace symskel::io::testing
