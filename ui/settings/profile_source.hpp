#pragma once
// Where the console's device profile comes from: one of the profiles compiled into the program, or a file.
#include <QString>
#include <QStringList>

#include "common/wording.hpp"
#include "talus/kinematics/device_profile.hpp"

namespace talus::ui {

/// "builtin:default" (resources/devices/default.json) and "builtin:paper"; anything else is a file path.
inline const QString kBuiltinDefaultProfile = QStringLiteral("builtin:default");
inline const QString kBuiltinPaperProfile = QStringLiteral("builtin:paper");
bool is_builtin_profile(const QString& source);

/// Throws kinematics::ProfileError naming the file (or built-in) and the field when it cannot be used.
kinematics::DeviceProfile load_profile(const QString& source);

/// The profile the console starts on when it was saved in Settings.
struct SavedProfile {
    QString source;  // what is in use: the saved source, or kBuiltinDefaultProfile standing in for it
    kinematics::DeviceProfile profile;
    /// Empty when the saved profile loaded. Otherwise what went wrong (for the window's banner) and why the
    /// device must not move until a profile is chosen (clinic::Clinic::set_run_block).
    Wording problem;
    Wording run_block;
};

/// A saved profile that stopped loading (a file moved or edited) must neither keep the console shut nor
/// let a platform move with a geometry nobody chose: the built-in default stands in for planning, and the
/// result carries a run block.
SavedProfile load_saved_profile(const QString& saved_source);

}  // namespace talus::ui
