#include "talus/clinic/range_measurement.hpp"

namespace talus::clinic {
namespace {

constexpr const char* kAxisNames[] = {"abduction/adduction", "dorsiflexion/plantarflexion",
                                      "eversion/inversion"};

kinematics::AngleRange& axis_of(kinematics::RangeOfMotion& range, int axis) {
    return axis == 0 ? range.abduction : axis == 1 ? range.dorsiflexion : range.eversion;
}

}  // namespace

void RangeMeasurement::mark(JogDirection direction, double clinical_deg) {
    marks_[static_cast<std::size_t>(direction)] = clinical_deg;
}

std::optional<double> RangeMeasurement::mark_deg(JogDirection direction) const {
    return marks_[static_cast<std::size_t>(direction)];
}

bool RangeMeasurement::empty() const {
    for (const auto& mark : marks_) {
        if (mark) {
            return false;
        }
    }
    return true;
}

MeasuredRange RangeMeasurement::range(const std::optional<sessions::RomAssessment>& previous) const {
    MeasuredRange measured;
    kinematics::RangeOfMotion range = previous ? previous->pain_free : kinematics::RangeOfMotion{};
    for (int axis = 0; axis < 3; ++axis) {
        const JogDirection positive_direction = jog_direction_for(axis, +1.0);
        const JogDirection negative_direction = jog_direction_for(axis, -1.0);
        const std::optional<double> positive = mark_deg(positive_direction);
        const std::optional<double> negative = mark_deg(negative_direction);
        if (!positive && !negative && previous) {
            measured.carried_note +=
                std::string(measured.carried_note.empty() ? "" : ", ") + kAxisNames[axis];
            continue;
        }
        if (!positive) {
            measured.missing.push_back(positive_direction);
        }
        if (!negative) {
            measured.missing.push_back(negative_direction);
        }
        if (positive && negative) {
            if (*negative > *positive) {
                measured.crossed_axes.push_back(axis);
            }
            axis_of(range, axis) = {*negative, *positive};
        }
    }
    if (measured.missing.empty() && measured.crossed_axes.empty()) {
        measured.range = range;
        if (!measured.carried_note.empty()) {
            measured.carried_note = "not measured on the device, kept from the assessment of " +
                                    previous->assessed_at + ": " + measured.carried_note;
        }
    }
    return measured;
}

}  // namespace talus::clinic
