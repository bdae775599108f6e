#pragma once
// A range of motion measured on the device: while the therapist jogs each direction slowly, the patient
// says stop, and the therapist marks the foot's measured angle there. The marks make an assessment like one
// typed in from a goniometer, with its source (device), the jog's speed and the jog run.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "talus/clinic/jog_direction.hpp"
#include "talus/kinematics/device_profile.hpp"
#include "talus/sessions/rom_assessment.hpp"

namespace talus::clinic {

/// The pain-free range the marks give, or what keeps them from giving one.
struct MeasuredRange {
    std::optional<kinematics::RangeOfMotion> range;
    /// Directions whose mark is missing on an axis that has the other (an axis with neither keeps the
    /// previous assessment's range; with no previous assessment every direction must be marked).
    std::vector<JogDirection> missing;
    /// Axes whose marks are the wrong way round (the dorsiflexion mark below the plantarflexion one).
    std::vector<int> crossed_axes;
    /// The axes taken from the previous assessment, for the assessment's notes (English).
    std::string carried_note;
};

class RangeMeasurement {
  public:
    /// The foot's angle (degrees, the axis's signed convention) where the patient said stop in `direction`.
    void mark(JogDirection direction, double clinical_deg);
    std::optional<double> mark_deg(JogDirection direction) const;
    bool empty() const;
    void clear() { marks_ = {}; }
    /// The range these marks give, axes without marks from `previous` (the patient's latest assessment).
    MeasuredRange range(const std::optional<sessions::RomAssessment>& previous) const;

  private:
    std::array<std::optional<double>, kJogDirections.size()> marks_{};
};

}  // namespace talus::clinic
