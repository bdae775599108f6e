#pragma once
// What a run is asked for: a plan, for a patient, on a device.
#include <cstdint>
#include <optional>

#include "talus/clinic/device_setup.hpp"
#include "talus/sessions/patient.hpp"
#include "talus/sessions/session_plan.hpp"

namespace talus::clinic {

struct RunRequest {
    sessions::Patient patient;
    /// Validated again for this patient and device before anything moves.
    sessions::SessionPlan plan;
    /// The plan's id in the store when it was saved there.
    std::optional<std::int64_t> plan_id;
    DeviceSetup device;
};

}  // namespace talus::clinic
