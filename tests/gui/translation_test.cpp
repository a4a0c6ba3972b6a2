// The Simplified Chinese translation (build/share/symskel/translations, as installed) is complete: with it every
// menu and every action of the main window, and the About box, read in Chinese.
#include "document.h"
#include "main_window.h"

#include "symskel/version.h"

#include <QAction>
#include <QApplication>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QTranslator>

#include <gtest/gtest.h>

#include <algorithm>

namespace symskel::gui {
namespace {

bool hasChinese(const QString& text) {
  return std::any_of(text.begin(), text.end(), [](QChar c) { return c.unicode() >= 0x4E00 && c.unicode() <= 0x9FFF; });
}

TEST(Translation, TheMainWindowReadsInChinese) {
  QTranslator translator;
  ASSERT_TRUE(translator.load(QLocale(QLocale::Chinese, QLocale::China), "symskel", "_", SYMSKEL_TRANSLATIONS_DIR));
  QApplication::installTranslator(&translator);
  {
    Document doc;
    MainWindow window(&doc);
    window.setInteractive(false);
    int actions = 0;
    QStringList untranslated;
    for (QAction* menu : window.menuBar()->actions()) {
      EXPECT_TRUE(hasChinese(menu->text())) << menu->text().toStdString();
      for (QAction* action : menu->menu()->actions()) {
        if (action->isSeparator() || action->text().isEmpty()) continue;
        ++actions;
        if (!hasChinese(action->text())) untranslated << action->text();
      }
    }
    EXPECT_GT(actions, 20);
    EXPECT_TRUE(untranslated.isEmpty()) << untranslated.join(" | ").toStdString();
    // The About box too, with the version and the revision filled in.
    const QString about = MainWindow::aboutText();
    EXPECT_TRUE(hasChinese(about)) << about.toStdString();
    EXPECT_TRUE(about.contains(QString::fromUtf8(symskel::version()))) << about.toStdString();
    EXPECT_TRUE(about.contains(QString::fromUtf8(symskel::gitRevision()))) << about.toStdString();
  }
  QApplication::removeTranslator(&translator);
}

}  // namespace
}  // namespace symskel::gui
