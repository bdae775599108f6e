#include "talus/sessions/replay.hpp"

#include <algorithm>
#include <sstream>

#include "talus/kinematics/device_profile_json.hpp"
#include "talus/kinematics/forward_kinematics.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/private_files.hpp"

namespace talus::sessions {
namespace {

constexpr double kToDegrees = 180.0 / std::numbers::pi;

void write_optional_vector(std::ostream& out, const std::optional<Eigen::Vector3d>& values, double scale) {
    for (int i = 0; i < 3; ++i) {
        out << ',';
        if (values) {
            out << (*values)[i] * scale;
        }
    }
}

}  // namespace

RunReplay RunReplay::load(const SessionStore& store, std::int64_t run_id) {
    RunReplay replay;
    const auto run = store.run(run_id);
    if (!run) {
        throw StoreError(store.file().string() + ": no run with id " + std::to_string(run_id));
    }
    replay.run_ = *run;
    if (run->kind == RunKind::kJog) {
        replay.plan_.name = run->plan_name;  // a jog played no plan: its frozen settings are not one
    } else {
        replay.plan_ = parse_plan(run->plan_json, PlanText::kAsRecorded);  // a run of long ago replays
    }
    replay.profile_ = kinematics::parse_device_profile(run->profile_json);
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(replay.profile_);
    kinematics::ForwardKinematicsOptions fk;
    for (LoggedSample& logged : store.samples(run_id)) {
        ReplaySample sample;
        sample.sequence = logged.sequence;
        sample.commanded = logged.commanded;
        sample.measured_lengths_m = logged.measured_lengths_m;
        sample.measured_angles_rad = logged.measured_angles_rad;
        sample.device = logged.device;
        if (sample.measured_lengths_m && !sample.measured_angles_rad) {
            // Warm-started from the commanded pose: the measured one is close to it when the device follows.
            fk.initial_angles_rad = logged.commanded.angles_rad;
            const auto solved = kinematics::forward_kinematics(mechanism, *sample.measured_lengths_m, fk);
            if (solved.converged) {
                sample.measured_angles_rad = solved.angles_rad;
            }
        }
        replay.samples_.push_back(std::move(sample));
    }
    replay.events_ = store.events(run_id);
    return replay;
}

std::size_t RunReplay::index_at(double t_s) const {
    const auto after =
        std::upper_bound(samples_.begin(), samples_.end(), t_s,
                         [](double t, const ReplaySample& sample) { return t < sample.commanded.t_s; });
    return after == samples_.begin() ? 0 : static_cast<std::size_t>(after - samples_.begin()) - 1;
}

std::vector<TrajectorySample> RunReplay::commanded_stream() const {
    std::vector<TrajectorySample> stream;
    stream.reserve(samples_.size());
    for (const ReplaySample& sample : samples_) {
        stream.push_back(sample.commanded);
    }
    return stream;
}

std::string replay_to_csv(const RunReplay& replay) {
    std::ostringstream out;
    out.precision(10);
    out << "sequence,t_s,exercise,repetition,phase,psi_deg,theta_deg,phi_deg,l1_m,l2_m,l3_m,v1_m_s,v2_m_s,v3_"
           "m_s,"
           "measured_l1_m,measured_l2_m,measured_l3_m,measured_psi_deg,measured_theta_deg,measured_phi_deg,"
           "device_time_s,device_state,device_fault_bits\n";
    for (const ReplaySample& sample : replay.samples()) {
        const TrajectorySample& c = sample.commanded;
        out << sample.sequence << ',' << c.t_s << ',' << c.exercise_index << ',' << c.repetition << ','
            << phase_name(c.phase);
        for (int i = 0; i < 3; ++i) {
            out << ',' << c.angles_rad[i] * kToDegrees;
        }
        for (int i = 0; i < 3; ++i) {
            out << ',' << c.lengths_m[i];
        }
        for (int i = 0; i < 3; ++i) {
            out << ',' << c.leg_speeds_m_s[i];
        }
        write_optional_vector(out, sample.measured_lengths_m, 1.0);
        write_optional_vector(out, sample.measured_angles_rad, kToDegrees);
        if (sample.device) {
            out << ',' << sample.device->device_time_s << ',' << sample.device->state << ','
                << sample.device->fault_bits;
        } else {
            out << ",,,";
        }
        out << '\n';
    }
    return out.str();
}

void export_replay_csv(const RunReplay& replay, const std::filesystem::path& file) {
    // A run's samples are health data: owner-only, like the database they come from.
    write_private_file(file, replay_to_csv(replay));
}

}  // namespace talus::sessions
