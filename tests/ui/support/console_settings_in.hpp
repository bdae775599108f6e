#pragma once
// What the console suites that build a whole MainWindow share: its settings in a scratch folder, and how a
// widget's place on the screen is said in a failure message.
#include <string>

#include <QRect>
#include <QString>
#include <QTemporaryDir>

#include "settings/console_settings.hpp"

namespace talus::ui {
class MainWindow;
}

namespace talus::ui::test {

/// A console on a fresh SQLite file in `dir`, the built-in default device profile, in `language`.
ConsoleSettings settings_in(const QTemporaryDir& dir, const QString& language = QStringLiteral("en"));
/// A patient `code` (right foot injured) chosen, a long plan (20 gentle repetitions) handed to the run, the
/// run time-scaled 4 times: ready for the checklist and Start.
void prepare_a_long_run(MainWindow& window, const std::string& code);
/// "WxH at (X, Y)".
QString rect_text(const QRect& rect);

}  // namespace talus::ui::test
