#include "support/console_settings_in.hpp"

#include "settings/profile_source.hpp"

namespace talus::ui::test {

ConsoleSettings settings_in(const QTemporaryDir& dir, const QString& language) {
    return {dir.filePath(QStringLiteral("talus.sqlite")), kBuiltinDefaultProfile, language};
}

QString rect_text(const QRect& rect) {
    return QStringLiteral("%1x%2 at (%3, %4)")
        .arg(rect.width())
        .arg(rect.height())
        .arg(rect.x())
        .arg(rect.y());
}

}  // namespace talus::ui::test
