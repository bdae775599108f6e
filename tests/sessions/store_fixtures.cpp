#include "store_fixtures.hpp"

#include "talus/kinematics/device_profile_json.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/trajectory.hpp"
#include "test_profiles.hpp"

namespace talus::testing {

StoreWithRun store_with_run(const std::filesystem::path& file) {
    sessions::SessionStore store(file);
    sessions::NewPatient new_patient;
    new_patient.code = "P-001";
    const sessions::Patient patient = store.add_patient(new_patient);
    sessions::NewRun run;
    run.patient_id = patient.id;
    run.plan_json =
        sessions::plan_to_json(single_exercise_plan(sessions::Movement::kDorsiflexion, -10, 15, 10, 50));
    run.profile_json = kinematics::device_profile_to_json(well_conditioned_profile());
    run.device = "sim";
    const sessions::RunRecord record = store.begin_run(run);
    return {std::move(store), patient, record};
}

std::vector<sessions::LoggedSample> logged_samples(std::size_t count, bool with_measured_angles) {
    const auto plan = single_exercise_plan(sessions::Movement::kDorsiflexion, -10, 15, 10, 50);
    const auto trajectory =
        sessions::expand_plan(plan, kinematics::make_mechanism(well_conditioned_profile()));
    std::vector<sessions::LoggedSample> samples;
    for (std::size_t i = 0; i < count; ++i) {
        sessions::LoggedSample sample;
        sample.sequence = static_cast<std::int64_t>(i);
        sample.commanded = trajectory.samples[i % trajectory.samples.size()];
        if (i % 2 == 1) {
            sample.measured_lengths_m = sample.commanded.lengths_m + Eigen::Vector3d::Constant(1e-4);
            if (with_measured_angles) {
                sample.measured_angles_rad = sample.commanded.angles_rad + Eigen::Vector3d::Constant(1e-3);
            }
            sample.device = sessions::DeviceReport{sample.commanded.t_s + 0.002, "moving", 0};
        }
        samples.push_back(sample);
    }
    return samples;
}

}  // namespace talus::testing
