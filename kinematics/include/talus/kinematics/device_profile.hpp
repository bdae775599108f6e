#pragma once
// What a device profile file says about one platform: its geometry, its limits and the clinical range it is
// meant to cover. Value type; see device_profile_json.hpp for the file format.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "talus/kinematics/load_cases.hpp"

namespace talus::kinematics {

struct AngleRange {
    double min_deg = 0.0;
    double max_deg = 0.0;
    bool contains(double value_deg) const { return value_deg >= min_deg && value_deg <= max_deg; }
    double span_deg() const { return max_deg - min_deg; }
    /// Values from min to max, both included, at most step_deg apart (one value for a zero-width range).
    std::vector<double> samples(double step_deg) const;
    bool operator==(const AngleRange&) const = default;
};

/// The clinical range per movement, in each axis's signed convention (see pose.hpp).
struct RangeOfMotion {
    AngleRange abduction;     // psi
    AngleRange dorsiflexion;  // theta
    AngleRange eversion;      // phi
    const AngleRange& axis(int index) const;
    bool operator==(const RangeOfMotion&) const = default;
};

/// The height of the ankle's axis above the foot plate's top when neither the profile nor the patient says:
/// an adult's lateral malleolus stands about 7-9 cm above the sole (docs/statics.md, "The ankle's own axis").
inline constexpr double kDefaultAnkleAxisHeight_m = 0.08;

/// The ranges the paper requires (section IV.A): theta -20..30, phi -10..20, psi -10..10 degrees.
RangeOfMotion paper_clinical_range();

struct DeviceProfile {
    std::string name;
    double base_radius_m = 0.0;      // Ra, eq. (2)
    double platform_radius_m = 0.0;  // Rb, eq. (3)
    double stroke_min_m = 0.0;       // shortest leg length (joint centre to joint centre)
    double stroke_max_m = 0.0;
    double pivot_height_m = 0.0;             // the passive central spherical joint, above the base centre
    double platform_joint_offset_deg = 0.0;  // B_i at 0/120/240 deg plus this; 0 is the paper's layout
    std::optional<double> max_actuator_speed_m_s;
    std::optional<double> max_actuator_force_n;
    std::optional<double> universal_joint_max_deg;  // leg against the base normal
    std::optional<double> spherical_joint_max_deg;  // leg against the platform normal
    std::optional<RangeOfMotion> rom;
    /// What the device must carry and produce (load_cases.hpp); absent in older files.
    std::optional<LoadCases> load_cases;
    /// Each component's mass in kg, by name, when the maker gives them: the portability requirement (at
    /// most 2.5 kg) is only judged from these, never from an estimate.
    std::optional<std::map<std::string, double>> component_masses_kg;
    /// The ankle's axis above the foot plate's top (ankle_axis_shift.hpp); a patient's own value overrides
    /// it. Absent: kDefaultAnkleAxisHeight_m.
    std::optional<double> ankle_axis_height_m;
    /// The most the ankle's axis may move from its neutral place (the strap and the tissue absorb it): a
    /// clinical limit every sample of a plan is checked against. Absent: not checked.
    std::optional<double> ankle_shift_max_m;

    /// The profile's own clinical range, or the paper's when the profile sets none.
    RangeOfMotion clinical_range() const { return rom.value_or(paper_clinical_range()); }
    /// The profile's own load cases, or the documented defaults when it gives none.
    LoadCases effective_load_cases() const { return load_cases.value_or(default_load_cases()); }
    double effective_ankle_axis_height_m() const {
        return ankle_axis_height_m.value_or(kDefaultAnkleAxisHeight_m);
    }
    /// Field by field: two profiles are the same device when every number and the name agree.
    bool operator==(const DeviceProfile&) const = default;
};

}  // namespace talus::kinematics
