#pragma once
// A run read back from the store as the same sample stream the device was sent, with what the device
// measured beside it, so that the 3D view and the plots can play it at any speed and scrub.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/pose.hpp"
#include "talus/sessions/run_record.hpp"
#include "talus/sessions/session_plan.hpp"
#include "talus/sessions/session_store.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::sessions {

struct ReplaySample {
    std::int64_t sequence = 0;
    TrajectorySample commanded;
    std::optional<kinematics::LegLengths> measured_lengths_m;
    /// As logged, or by forward kinematics on the frozen profile from the measured lengths; absent when
    /// nothing was measured or FK found no trustworthy answer.
    std::optional<kinematics::Angles> measured_angles_rad;
    std::optional<DeviceReport> device;  // what the answering feedback said of the device
};

class RunReplay {
  public:
    /// Reads the run, its samples and events; throws StoreError when the run does not exist, and
    /// PlanError/ProfileError when its frozen copies cannot be read back.
    static RunReplay load(const SessionStore& store, std::int64_t run_id);

    const RunRecord& run() const { return run_; }
    const SessionPlan& plan() const { return plan_; }
    const kinematics::DeviceProfile& profile() const { return profile_; }
    const std::vector<ReplaySample>& samples() const { return samples_; }
    const std::vector<StoredEvent>& events() const { return events_; }
    double duration_s() const { return samples_.empty() ? 0.0 : samples_.back().commanded.t_s; }
    /// The index of the last sample at or before t_s (0 before the start), for scrubbing.
    std::size_t index_at(double t_s) const;
    /// The commanded stream alone, exactly as it was streamed.
    std::vector<TrajectorySample> commanded_stream() const;

  private:
    RunRecord run_;
    SessionPlan plan_;
    kinematics::DeviceProfile profile_;
    std::vector<ReplaySample> samples_;
    std::vector<StoredEvent> events_;
};

/// Header "sequence,t_s,exercise,repetition,phase,psi_deg,theta_deg,phi_deg,l1_m,l2_m,l3_m,
/// v1_m_s,v2_m_s,v3_m_s,measured_l1_m,measured_l2_m,measured_l3_m,measured_psi_deg,measured_theta_deg,
/// measured_phi_deg"; missing measurements are empty cells.
std::string replay_to_csv(const RunReplay& replay);
/// Writes replay_to_csv to a file, owner-only (0600: write_private_file); throws StoreError naming the file
/// when it cannot be written.
void export_replay_csv(const RunReplay& replay, const std::filesystem::path& file);

}  // namespace talus::sessions
