// core must know nothing of Qt or VTK (docs/design.md §1): besides CMake never putting their include folders on
// core's path, no source of core may even name them.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

namespace {

TEST(CoreIsolation, NoSourceIncludesQtOrVtk) {
  // Qt headers are <QClass> or <QtModule/...>; VTK headers are <vtkClass.h>.
  const std::regex forbidden(R"(#\s*include\s*[<"](Q[A-Z][A-Za-z]*|Qt[A-Za-z]*/|vtk)[^>"]*[>"])");
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(SYMSKEL_CORE_DIR)) {
    if (!entry.is_regular_file()) continue;
    const auto ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cpp" && ext != ".txt") continue;
    ++files;
    std::ifstream in(entry.path());
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
      ++lineNo;
      EXPECT_FALSE(std::regex_search(line, forbidden)) << entry.path() << ":" << lineNo << ": " << line;
      if (ext == ".txt") EXPECT_EQ(line.find("Qt6::"), std::string::npos) << entry.path() << ":" << lineNo;
      if (ext == ".txt") EXPECT_EQ(line.find("VTK::"), std::string::npos) << entry.path() << ":" << lineNo;
    }
  }
  EXPECT_GT(files, 10);
}

}  // namespace
