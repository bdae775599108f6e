#pragma once
// Which device a homing move or a run talks to, for which geometry, and how fast its clock runs.
#include <QString>

#include "talus/kinematics/device_profile.hpp"

namespace talus::clinic {

struct DeviceSetup {
    /// "sim" (the simulated platform in this process) or "serial:PATH" (a controller, or talus-devsim).
    QString device = QStringLiteral("sim");
    kinematics::DeviceProfile profile;
    /// Session seconds per wall second: 1 for a patient; more plays the simulated device faster (tests).
    double time_scale = 1.0;

    bool operator==(const DeviceSetup&) const = default;
};

}  // namespace talus::clinic
