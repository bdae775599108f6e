// The console fits the clinic's 1280x800 screens: the main window's smallest size, frame included, and
// every screen inside its tab area at 1280x800, in English and in Spanish (whose words are longer).
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "settings/profile_source.hpp"
#include "settings/settings_screen.hpp"
#include "shell/main_window.hpp"
#include "support/console_settings_in.hpp"
#include "support/profiles.hpp"
#include "support/ui_test_support.hpp"

using talus::ui::MainWindow;

using talus::ui::test::settings_in;

namespace {

// 1280x800 less what a window manager's title bar and a taskbar take.
constexpr int kMaxWidth = 1280;
constexpr int kMaxHeight = 760;

QString sizes_of_screens(const MainWindow& window) {
    QStringList sizes;
    for (int i = 0; i < window.screens()->count(); ++i) {
        const QSize hint = window.screens()->widget(i)->minimumSizeHint();
        sizes << QStringLiteral("%1 %2x%3")
                     .arg(window.screens()->widget(i)->objectName())
                     .arg(hint.width())
                     .arg(hint.height());
    }
    return sizes.join(QStringLiteral(", "));
}

}  // namespace

class WindowSizeTest : public QObject {
    Q_OBJECT
  private slots:
    void the_window_fits_1280_by_800_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("English") << QStringLiteral("en");
        QTest::newRow("Spanish") << QStringLiteral("es");
    }

    void the_window_fits_1280_by_800() {
        QFETCH(QString, language);
        QTemporaryDir dir;
        MainWindow window(settings_in(dir, language), talus::testing::default_profile());
        window.show();
        QCoreApplication::processEvents();
        const QSize smallest = window.minimumSizeHint();
        QVERIFY2(smallest.width() <= kMaxWidth && smallest.height() <= kMaxHeight,
                 qPrintable(QStringLiteral("the window needs %1x%2; its screens: %3")
                                .arg(smallest.width())
                                .arg(smallest.height())
                                .arg(sizes_of_screens(window))));
        window.resize(1280, 800);
        QCoreApplication::processEvents();
        const QSize tab_area = window.screens()->currentWidget()->size();
        for (int i = 0; i < window.screens()->count(); ++i) {
            window.screens()->setCurrentIndex(i);
            QCoreApplication::processEvents();
            QWidget* screen = window.screens()->widget(i);
            const QSize needed = screen->minimumSizeHint();
            QVERIFY2(needed.width() <= tab_area.width() && needed.height() <= tab_area.height(),
                     qPrintable(QStringLiteral("%1 needs %2x%3, the tab area is %4x%5")
                                    .arg(screen->objectName())
                                    .arg(needed.width())
                                    .arg(needed.height())
                                    .arg(tab_area.width())
                                    .arg(tab_area.height())));
            QCOMPARE(screen->size(), tab_area);  // nothing forced the window to grow
        }
    }
};

TALUS_UI_SUITE(shell, WindowSizeTest);
#include "window_size_test.moc"
