// The GUI tests' main: a QApplication (with the VTK surface format set before it, as in the studio) around
// GoogleTest. Listing the tests needs no display, so no QApplication is made for --gtest_list_tests.
#include "vtk_view.h"

#include <QApplication>
#include <QStandardPaths>

#include <gtest/gtest.h>

#include <cstring>

int main(int argc, char** argv) {
  bool listing = false;
  for (int i = 1; i < argc; ++i) listing = listing || std::strcmp(argv[i], "--gtest_list_tests") == 0;
  ::testing::InitGoogleTest(&argc, argv);
  if (listing) return RUN_ALL_TESTS();
  symskel::gui::VtkView::setDefaultSurfaceFormat();
  QStandardPaths::setTestModeEnabled(true);  // QSettings and autosave stay out of the user's folders
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SymSkelTests");
  QApplication::setApplicationName("SymSkel Studio Tests");
  return RUN_ALL_TESTS();
}
