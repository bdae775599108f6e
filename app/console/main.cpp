// talus: the therapist console. Runs on a desktop, under Xvfb, or with QT_QPA_PLATFORM=offscreen
// (where the 3D view shows a placeholder).
#include <QApplication>

#include "console_options.hpp"
#include "shell/main_window.hpp"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Talus"));
    QApplication::setApplicationName(QStringLiteral("talus"));
    QApplication::setApplicationVersion(QStringLiteral(TALUS_VERSION));

    const talus::console::ConsoleStart start =
        talus::console::prepare_console_start(app, QStringLiteral("Talus ankle rehabilitation console"));
    talus::ui::MainWindow window(start.settings, start.profile, start.problem, start.run_block);
    window.show();
    return QApplication::exec();
}
