#pragma once
// What a jog is asked for: the platform moved by hand, for a patient, on a device (run_service.hpp).
#include "talus/clinic/device_setup.hpp"
#include "talus/kinematics/foot_side.hpp"
#include "talus/sessions/patient.hpp"

namespace talus::clinic {

struct JogRequest {
    sessions::Patient patient;
    DeviceSetup device;
    /// The foot on the platform, confirmed by the clinician: a jog control names the foot's direction.
    kinematics::FootSide side = kinematics::FootSide::kRight;
    /// How fast a held control turns the foot (0 < speed <= device::kMaxJogAngularSpeed_deg_s).
    double speed_deg_s = 5.0;
    /// A device that is not ready is reset and homed first only when this is set: only with the foot off the
    /// platform. Otherwise such a jog does not start, and says why.
    bool home_when_needed = false;
};

}  // namespace talus::clinic
