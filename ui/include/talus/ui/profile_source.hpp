#pragma once
// Where the console's device profile comes from: one of the profiles compiled into the program, or a file.
#include <QString>
#include <QStringList>

#include "talus/kinematics/device_profile.hpp"

namespace talus::ui {

/// "builtin:default" (resources/devices/default.json) and "builtin:paper"; anything else is a file path.
inline const QString kBuiltinDefaultProfile = QStringLiteral("builtin:default");
inline const QString kBuiltinPaperProfile = QStringLiteral("builtin:paper");
bool is_builtin_profile(const QString& source);

/// Throws kinematics::ProfileError naming the file (or built-in) and the field when it cannot be used.
kinematics::DeviceProfile load_profile(const QString& source);

}  // namespace talus::ui
