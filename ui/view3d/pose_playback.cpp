#include "view3d/pose_playback.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace talus::ui {

namespace {
// A tick per display frame at 60 Hz; the pose shown is computed from elapsed wall time, not tick counts,
// so a late tick never slows the playback down.
constexpr int kTickMs = 16;
}  // namespace

PosePlayback::PosePlayback(QObject* parent) : QObject(parent) {
    timer_.setInterval(kTickMs);
    timer_.setTimerType(Qt::PreciseTimer);
    connect(&timer_, &QTimer::timeout, this, &PosePlayback::on_tick);
}

void PosePlayback::set_samples(std::vector<TimedPose> samples) {
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const TimedPose& sample = samples[i];
        if (!std::isfinite(sample.time_s) || !sample.angles_deg.allFinite()) {
            throw std::invalid_argument("sample " + std::to_string(i) +
                                        " has a time or angle that is not a number");
        }
        if (i > 0 && sample.time_s < samples[i - 1].time_s) {
            throw std::invalid_argument("sample " + std::to_string(i) + " is earlier than the one before it");
        }
    }
    pause();
    samples_ = std::move(samples);
    position_s_ = samples_.empty() ? 0.0 : samples_.front().time_s;
    emit samples_changed(duration_s());
    seek(position_s_);
}

std::vector<TimedPose>::const_iterator PosePlayback::first_after(double time_s) const {
    return std::upper_bound(samples_.begin(), samples_.end(), time_s,
                            [](double t, const TimedPose& sample) { return t < sample.time_s; });
}

std::optional<Eigen::Vector3d> PosePlayback::measured_at(double time_s) const {
    const auto after = first_after(time_s);
    if (after == samples_.begin()) {
        return samples_.empty() ? std::nullopt : samples_.front().measured_deg;
    }
    return (after - 1)->measured_deg;
}

Eigen::Vector3d PosePlayback::pose_at(double time_s) const {
    if (samples_.empty()) {
        return Eigen::Vector3d::Zero();
    }
    const auto after = first_after(time_s);
    if (after == samples_.begin()) {
        return samples_.front().angles_deg;
    }
    if (after == samples_.end()) {
        return samples_.back().angles_deg;
    }
    const TimedPose& before = *(after - 1);
    const double span = after->time_s - before.time_s;
    const double t = span > 0.0 ? (time_s - before.time_s) / span : 0.0;
    return before.angles_deg + t * (after->angles_deg - before.angles_deg);
}

void PosePlayback::play() {
    if (samples_.empty() || playing()) {
        return;
    }
    if (position_s_ >= duration_s()) {
        seek(samples_.front().time_s);  // play again from the start
    }
    wall_clock_.start();
    timer_.start();
    emit playing_changed(true);
}

void PosePlayback::pause() {
    if (!playing()) {
        return;
    }
    timer_.stop();
    emit playing_changed(false);
}

void PosePlayback::seek(double time_s) {
    if (samples_.empty() || !std::isfinite(time_s)) {
        return;
    }
    position_s_ = std::clamp(time_s, samples_.front().time_s, duration_s());
    emit position_changed(position_s_);
    emit pose_changed(pose_at(position_s_));
    emit measured_changed(measured_at(position_s_));
}

void PosePlayback::set_speed(double factor) {
    if (std::isfinite(factor) && factor > 0.0) {
        speed_ = factor;
    }
}

void PosePlayback::advance(double wall_seconds) {
    seek(position_s_ + wall_seconds * speed_);
    if (position_s_ >= duration_s()) {
        pause();
        emit finished();
    }
}

void PosePlayback::on_tick() {
    advance(static_cast<double>(wall_clock_.restart()) / 1000.0);
}

}  // namespace talus::ui
