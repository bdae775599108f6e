#pragma once
// What the console suites that build a whole MainWindow share: its settings in a scratch folder, and how a
// widget's place on the screen is said in a failure message.
#include <QRect>
#include <QString>
#include <QTemporaryDir>

#include "settings/console_settings.hpp"

namespace talus::ui::test {

/// A console on a fresh SQLite file in `dir`, the built-in default device profile, in `language`.
ConsoleSettings settings_in(const QTemporaryDir& dir, const QString& language = QStringLiteral("en"));
/// "WxH at (X, Y)".
QString rect_text(const QRect& rect);

}  // namespace talus::ui::test
