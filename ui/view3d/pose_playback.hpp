#pragma once
// Plays a list of timed poses at a chosen speed: play, pause, scrub, faster and slower. Drives the 3D view
// from a plan's trajectory or a logged run; the poses between samples are interpolated linearly.
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include "view3d/timed_pose.hpp"

namespace talus::ui {

class PosePlayback : public QObject {
    Q_OBJECT
  public:
    explicit PosePlayback(QObject* parent = nullptr);

    /// Throws std::invalid_argument naming the sample when a time or angle is not finite or times go back.
    void set_samples(std::vector<TimedPose> samples);
    bool empty() const { return samples_.empty(); }
    double duration_s() const { return samples_.empty() ? 0.0 : samples_.back().time_s; }
    double position_s() const { return position_s_; }
    double speed() const { return speed_; }
    bool playing() const { return timer_.isActive(); }
    /// The interpolated pose at a time, clamped to the ends of the list.
    Eigen::Vector3d pose_at(double time_s) const;
    /// What was measured at the last sample at or before a time (never interpolated: it is a record).
    std::optional<Eigen::Vector3d> measured_at(double time_s) const;

  public slots:
    void play();
    void pause();
    void seek(double time_s);
    /// A factor of real time, > 0 (0.25 to 8 in the controls).
    void set_speed(double factor);
    /// Moves on by a span of wall time at the current speed, as the timer does (tests and benchmarks).
    void advance(double wall_seconds);

  signals:
    void pose_changed(const Eigen::Vector3d& angles_deg);
    void measured_changed(const std::optional<Eigen::Vector3d>& angles_deg);
    void position_changed(double time_s);
    void playing_changed(bool playing);
    void samples_changed(double duration_s);
    void finished();

  private:
    void on_tick();

    std::vector<TimedPose>::const_iterator first_after(double time_s) const;

    std::vector<TimedPose> samples_;
    double position_s_ = 0.0;
    double speed_ = 1.0;
    QTimer timer_;
    QElapsedTimer wall_clock_;
};

}  // namespace talus::ui
