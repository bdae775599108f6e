// Runs every registered UI suite in one QApplication; the exit status is the number of suites that failed.
#include <QApplication>
#include <QStandardPaths>
#include <cstdio>
#include <map>

#include "ui_test_support.hpp"

namespace talus::ui::test {
std::map<std::string, SuiteRunner>& suites();
}

int main(int argc, char** argv) {
    // Settings and data of the tests never touch the therapist's own.
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("TalusTests"));
    QApplication::setApplicationName(QStringLiteral("talus_ui_tests"));
    try {
        std::printf("UI suites with TALUS_EXPECT_3D=%d\n", talus::ui::test::expect_3d() ? 1 : 0);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 2;
    }
    int failed = 0;
    for (const auto& [name, run] : talus::ui::test::suites()) {
        failed += run(argc, argv) != 0 ? 1 : 0;
    }
    return failed;
}
