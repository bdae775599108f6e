#pragma once
// What a jog may move the foot through. A jog keeps to what a plan is validated against, pose by pose: the
// mechanism (stroke, joints), the margin from singular poses and the profile's clinical range, judged on the
// foot's angles. Not the patient's pain-free range: jogging slowly while the patient says where it hurts is
// how that range is measured (the speed is capped for it, device/streaming/jog.hpp).
//
// A step from an allowed pose must land on an allowed one. A step from a pose already outside a limit (an
// emergency stop at the end of a range on a looser profile, say) may only go back toward it: it must not
// go further outside on any axis, nor closer to a singular pose. That is what lets a jog bring the foot
// back after an emergency stop.
#include <optional>
#include <string>

#include <QString>

#include "talus/clinic/pose_verdict.hpp"
#include "talus/device/streaming/jog.hpp"

namespace talus::clinic {

/// Why a jog step was held.
struct JogHold {
    enum class Cause { kClinicalRange, kSingularity, kMechanism };
    Cause cause = Cause::kMechanism;
    /// kClinicalRange: the foot's axis (0 abduction, 1 dorsiflexion, 2 eversion) and the bound it would pass.
    int axis = 0;
    double bound_deg = 0.0;
    /// For the run's events (the device layer logs it).
    std::string english;
};

/// Whether the step from `from_rad` to `to_rad` (the platform's angles) may be made on this foot; the
/// patient's pain-free range in `limits` is not used (see above).
std::optional<JogHold> judge_jog_step(const kinematics::Mechanism& mechanism, const PoseLimits& limits,
                                      kinematics::FootSide side, const kinematics::Angles& from_rad,
                                      const kinematics::Angles& to_rad);

/// judge_jog_step as the streamer asks it (its own copies of the mechanism and limits: it runs on the
/// streamer's thread).
device::JogStepCheck jog_step_check(kinematics::Mechanism mechanism, PoseLimits limits,
                                    kinematics::FootSide side);

/// "Held at the clinical range's limit: dorsiflexion 30°." in the language of the moment.
QString jog_hold_words(const JogHold& hold);

}  // namespace talus::clinic
