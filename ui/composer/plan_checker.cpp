#include "composer/plan_checker.hpp"

#include <chrono>
#include <exception>
#include <limits>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QtConcurrent/QtConcurrentRun>

#include "talus/kinematics/ankle_axis_shift.hpp"
#include "talus/kinematics/session_leg_force.hpp"

namespace talus::ui {

PlanChecker::PlanChecker(QObject* parent) : QObject(parent) {
    connect(&watcher_, &QFutureWatcher<std::shared_ptr<const PlanCheck>>::finished, this,
            &PlanChecker::finish);
}

PlanChecker::~PlanChecker() {
    watcher_.waitForFinished();
}

void PlanChecker::check(const sessions::SessionPlan& plan, const kinematics::DeviceProfile& profile,
                        kinematics::FootSide side, const sessions::ValidationOptions& options) {
    Request request{++generation_, plan, profile, side, options};
    emit checking();
    if (watcher_.isRunning()) {
        queued_ = std::move(request);
        return;
    }
    start(std::move(request));
}

void PlanChecker::start(Request request) {
    watcher_.setFuture(QtConcurrent::run([request = std::move(request)] {
        auto result = std::make_shared<PlanCheck>(
            check_now(request.plan, request.profile, request.side, request.options));
        result->generation = request.generation;
        return std::shared_ptr<const PlanCheck>(std::move(result));
    }));
}

void PlanChecker::finish() {
    std::shared_ptr<const PlanCheck> result = watcher_.result();
    if (queued_) {
        Request next = std::move(*queued_);
        queued_.reset();
        start(std::move(next));
    }
    if (result->generation == generation_) {
        latest_ = result;
        emit checked(result);
    }
}

void PlanChecker::wait_until_idle() {
    // Bounded, so that a test or a caller can never hang here.
    constexpr int kLimitMs = 60'000;
    QElapsedTimer clock;
    clock.start();
    const auto delivered = [this] {
        return generation_ == 0 || (latest_ && latest_->generation == generation_);
    };
    while ((watcher_.isRunning() || queued_ || !delivered()) && clock.elapsed() < kLimitMs) {
        watcher_.waitForFinished();
        // The finished signal is queued to this thread: let it run so the result lands and the next starts.
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
}

PlanCheck PlanChecker::check_now(const sessions::SessionPlan& plan, const kinematics::DeviceProfile& profile,
                                 kinematics::FootSide side, const sessions::ValidationOptions& options) {
    const auto started = std::chrono::steady_clock::now();
    PlanCheck result;
    if (plan.exercises.empty()) {
        result.error =
            QCoreApplication::translate("talus::ui::PlanChecker", "The plan has no exercises yet.");
        return result;
    }
    try {
        const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile);
        const sessions::Trajectory trajectory = sessions::expand_plan(plan, mechanism, side);
        result.report = sessions::validate_trajectory(plan, trajectory, profile, mechanism, options);
        result.exercise_spans = trajectory.exercises;
        result.duration_s = trajectory.duration_s();
        const std::size_t count = trajectory.samples.size();
        result.time_s.reserve(count);
        result.lengths_m.reserve(count);
        result.worst_leg_force_n.reserve(count);
        result.ankle_shift_m.reserve(count);
        result.ankle_axis_height_m = options.ankle_axis_height_m.value_or(mechanism.ankle_axis_height_m);
        const kinematics::Angles* previous = nullptr;
        for (const sessions::TrajectorySample& sample : trajectory.samples) {
            result.time_s.push_back(sample.t_s);
            result.lengths_m.push_back(sample.lengths_m);
            // Holds and rests repeat one pose for many samples: its force and shift are the same.
            if (previous != nullptr && *previous == sample.angles_rad) {
                result.worst_leg_force_n.push_back(result.worst_leg_force_n.back());
                result.ankle_shift_m.push_back(result.ankle_shift_m.back());
                continue;
            }
            previous = &sample.angles_rad;
            const auto force = kinematics::session_leg_force(mechanism, sample.angles_rad);
            result.worst_leg_force_n.push_back(force ? force->max_abs_leg_force_n
                                                     : std::numeric_limits<double>::quiet_NaN());
            result.ankle_shift_m.push_back(
                kinematics::ankle_axis_shift(mechanism, sample.angles_rad, result.ankle_axis_height_m)
                    .shift_norm_m());
        }
        result.poses = timed_poses(trajectory);
    } catch (const std::exception& error) {
        result = PlanCheck{};
        result.error = QString::fromStdString(error.what());
    }
    result.elapsed_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    return result;
}

}  // namespace talus::ui
