#pragma once
// Expands and validates a plan off the UI thread, so that editing a 30-minute plan never freezes the window.
// Requests made while one is being checked are coalesced: only the newest plan is checked next, and a
// result for a plan that has since been edited is never delivered.
#include <memory>
#include <optional>
#include <vector>

#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/plan_validation.hpp"
#include "talus/sessions/session_plan.hpp"
#include "talus/sessions/trajectory.hpp"
#include "view3d/timed_pose.hpp"

namespace talus::ui {

/// What one check found, with the trajectory already reduced to what the plots and the 3D view show.
struct PlanCheck {
    std::uint64_t generation = 0;
    /// Why the plan cannot be expanded at all (a field out of the format's rules); empty otherwise.
    QString error;
    sessions::ValidationReport report;
    std::vector<sessions::ExerciseSpan> exercise_spans;
    std::vector<double> time_s;
    std::vector<kinematics::LegLengths> lengths_m;
    /// Per sample, the worst leg force a session asks at its pose (kinematics::session_leg_force, the
    /// function validation holds every pose to the rating with); NaN at a pose the statics refuse.
    std::vector<double> worst_leg_force_n;
    /// Per sample, how far the ankle's axis is from its neutral place (kinematics::ankle_axis_shift, at the
    /// patient's height, else the profile's: what validation checks against ankle_shift_max_m).
    std::vector<double> ankle_shift_m;
    double ankle_axis_height_m = 0.0;
    std::vector<TimedPose> poses;
    double duration_s = 0.0;
    double elapsed_ms = 0.0;
    bool expanded() const { return error.isEmpty(); }
};

class PlanChecker : public QObject {
    Q_OBJECT
  public:
    explicit PlanChecker(QObject* parent = nullptr);
    ~PlanChecker() override;

    /// `side`: the foot the plan is mirrored onto the platform for (validation depends on it).
    void check(const sessions::SessionPlan& plan, const kinematics::DeviceProfile& profile,
               kinematics::FootSide side, const sessions::ValidationOptions& options);
    bool busy() const { return watcher_.isRunning(); }
    /// The generation of the newest request: a result is current when it carries this one.
    std::uint64_t newest_generation() const { return generation_; }
    /// The newest request has been checked and every sample is valid.
    bool newest_is_valid() const {
        return latest_ && latest_->generation == generation_ && latest_->expanded() &&
               latest_->report.valid();
    }
    /// Waits for the check in flight and any queued one (tests, and the run screen before it starts).
    void wait_until_idle();
    /// The newest result delivered, if any.
    const std::shared_ptr<const PlanCheck>& latest() const { return latest_; }

    /// The check itself, on the calling thread.
    static PlanCheck check_now(const sessions::SessionPlan& plan, const kinematics::DeviceProfile& profile,
                               kinematics::FootSide side, const sessions::ValidationOptions& options);

  signals:
    void checking();
    void checked(std::shared_ptr<const PlanCheck> result);

  private:
    struct Request {
        std::uint64_t generation = 0;
        sessions::SessionPlan plan;
        kinematics::DeviceProfile profile;
        kinematics::FootSide side;
        sessions::ValidationOptions options;
    };
    void start(Request request);
    void finish();

    std::uint64_t generation_ = 0;
    std::optional<Request> queued_;
    QFutureWatcher<std::shared_ptr<const PlanCheck>> watcher_;
    std::shared_ptr<const PlanCheck> latest_;
};

}  // namespace talus::ui
