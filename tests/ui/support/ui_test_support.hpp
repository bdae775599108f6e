#pragma once
// What the console's UI suites share: which run this is, and small helpers (the profiles and plans are in
// tests/support).
#include <functional>
#include <string>
#include <vector>

#include <QImage>
#include <QString>

class QWidget;

namespace talus::ui::test {

/// TALUS_EXPECT_3D=1 under Xvfb, 0 headless: the suites check the 3D view renders, or shows its
/// placeholder. Unset is a mistake in how the suite was started, and fails the run.
bool expect_3d();
/// How many pixels differ between two pictures of the same size (by more than a small tolerance).
int differing_pixels(const QImage& a, const QImage& b);
/// Pixels that are clearly red (the colour of an unreachable platform).
int red_pixels(const QImage& image);

/// Shows the window and makes it the active one, as a click on it would: keys and shortcuts go to the active
/// window. Under Xvfb there is no window manager to do it. False when it never became active.
bool show_active(QWidget& window);

/// Answers the next question a screen asks (a modal QMessageBox) by clicking `button` once it is on screen,
/// and counts it in `asked` (which must outlive the question). Call it before the click that asks.
void answer_next_question(int button, int& asked);

/// One suite per QObject test class; each file registers its own, under its tests/ui folder.
using SuiteRunner = std::function<int(int argc, char** argv)>;
struct Suite {
    std::string folder;
    std::string name;
    SuiteRunner run;
};
int register_suite(const char* folder, const char* name, SuiteRunner runner);
/// By folder, then name.
const std::vector<Suite>& suites();

}  // namespace talus::ui::test

/// Registers a QtTest class of tests/ui/FOLDER with the runner in ui_test_main.cpp.
#define TALUS_UI_SUITE(folder, Class)                                            \
    static const int talus_suite_##Class =                                       \
        ::talus::ui::test::register_suite(#folder, #Class, [](int c, char** v) { \
            Class suite;                                                         \
            return QTest::qExec(&suite, c, v);                                   \
        })
