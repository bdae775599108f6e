#include "support/console_settings_in.hpp"

#include "run/run_screen.hpp"
#include "settings/profile_source.hpp"
#include "shell/main_window.hpp"
#include "support/plans.hpp"

namespace talus::ui::test {

ConsoleSettings settings_in(const QTemporaryDir& dir, const QString& language) {
    return {dir.filePath(QStringLiteral("talus.sqlite")), kBuiltinDefaultProfile, language};
}

void prepare_a_long_run(MainWindow& window, const std::string& code) {
    sessions::NewPatient new_patient;
    new_patient.code = code;
    new_patient.injured_side = sessions::Side::kRight;
    window.clinic().select_patient(window.clinic().store()->add_patient(new_patient).id);
    window.clinic().set_run_plan(testing::gentle_plan(20), std::nullopt);
    window.run_screen()->set_time_scale(4.0);
}

QString rect_text(const QRect& rect) {
    return QStringLiteral("%1x%2 at (%3, %4)")
        .arg(rect.width())
        .arg(rect.height())
        .arg(rect.x())
        .arg(rect.y());
}

}  // namespace talus::ui::test
