#include "view3d/platform_view.hpp"

#include <algorithm>

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QResizeEvent>
#include <QVBoxLayout>
#include <QtConcurrent>

#include "common/clinical_labels.hpp"
#include "common/flow_layout.hpp"
#include "common/key_bindings.hpp"
#include "talus/kinematics/ankle_axis_shift.hpp"
#include "talus/kinematics/rotation.hpp"
#include "talus/kinematics/workspace.hpp"
#include "view3d/display_probe.hpp"
#include "view3d/offscreen_vtk_widget.hpp"
#include "view3d/platform_scene.hpp"

namespace talus::ui {

namespace {

// The envelope is an overlay, not an analysis: 41 samples per axis (4.5 degree steps) draw a dense cloud
// in well under a second, where the workspace screen's 150 would take seconds.
constexpr int kEnvelopeSamples = 41;

std::vector<Eigen::Vector3d> toe_envelope(const kinematics::Mechanism& mechanism,
                                          const Eigen::Vector3d& toe_on_platform_m) {
    kinematics::WorkspaceOptions options;
    options.kind = kinematics::WorkspaceKind::kOrientation;
    options.samples = kEnvelopeSamples;
    options.keep_points = true;
    // Only a mechanism that make_mechanism accepted gets here, so the sweep's argument checks hold.
    const kinematics::WorkspaceResult sweep = kinematics::sweep_workspace(mechanism, options);
    std::vector<Eigen::Vector3d> toes;
    toes.reserve(sweep.points.size());
    for (const Eigen::Vector3d& angles_deg : sweep.points) {
        const kinematics::Angles angles_rad =
            kinematics::angles_from_degrees(angles_deg.x(), angles_deg.y(), angles_deg.z());
        toes.push_back(mechanism.pivot_m + kinematics::rotation_matrix(angles_rad) * toe_on_platform_m);
    }
    return toes;
}

/// The platform's angles in the foot's clinical words.
QString pose_in_words(const Eigen::Vector3d& platform_deg, kinematics::FootSide side) {
    return describe_pose(kinematics::clinical_angles(platform_deg, side));
}

}  // namespace

PlatformView::PlatformView(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    if (x_display_available()) {
        vtk_widget_ = new OffscreenVtkWidget(this);
        scene_ = std::make_unique<PlatformScene>(vtk_widget_->renderer());
        layout->addWidget(vtk_widget_, 1);
    } else {
        auto* placeholder = new QLabel(this);
        placeholder_ = placeholder;
        placeholder->setObjectName(QStringLiteral("platform_view_placeholder"));
        placeholder->setAlignment(Qt::AlignCenter);
        placeholder->setWordWrap(true);
        placeholder->setMinimumSize(320, 160);  // a message: its words, not a scene, need the room
        placeholder->setStyleSheet(QStringLiteral(
            "QLabel { background: #eef1f4; color: #3a4048; border: 2px dashed #9aa4ae; padding: 24px; }"));
        layout->addWidget(placeholder, 1);
    }
    layout->addWidget(build_controls());
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("platform_view_status"));
    status_->setWordWrap(true);
    status_->setTextFormat(Qt::PlainText);
    layout->addWidget(status_);

    connect(&envelope_watcher_, &QFutureWatcher<std::vector<Eigen::Vector3d>>::finished, this, [this] {
        if (envelope_generation_ != mechanism_generation_) {
            start_envelope_sweep();  // the profile changed while this one was computed
            return;
        }
        if (scene_) {
            scene_->set_envelope(envelope_watcher_.result());
            scene_->set_envelope_visible(envelope_wanted_);
            vtk_widget_->request_render();
        }
        envelope_ready_ = true;
        envelope_button_->setEnabled(true);
        emit envelope_computed();
    });
    retranslate();
}

void PlatformView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void PlatformView::retranslate() {
    if (placeholder_ != nullptr) {
        placeholder_->setText(
            tr("<b>3D view unavailable</b><br>No X display answers here (DISPLAY is unset or its server is "
               "not running), and the 3D renderer needs one.<br>Every pose is still checked below; run the "
               "console on a desktop or under Xvfb to see the platform."));
    }
    camera_label_->setText(tr("Camera:"));
    const std::array<QString, 4> camera_names{tr("Front"), tr("Side"), tr("Top"), tr("Free orbit")};
    for (std::size_t i = 0; i < camera_buttons_.size(); ++i) {
        camera_buttons_[i]->setText(camera_names[i]);
    }
    envelope_button_->setText(tr("Show reachable envelope"));
    envelope_button_->setToolTip(tr("Where the toes can go over every orientation the device can reach"));
    show_foot();
    if (has_mechanism_) {
        show_poses();
    }
}

void PlatformView::set_foot(kinematics::FootSide side) {
    if (side == foot_) {
        return;
    }
    foot_ = side;
    show_foot();
    if (has_mechanism_) {
        refresh();
    }
}

void PlatformView::show_foot() {
    if (scene_) {
        const QString name = foot_ == kinematics::FootSide::kLeft ? tr("Left foot") : tr("Right foot");
        scene_->set_foot(foot_, name.toStdString(), tr("medial").toStdString(), tr("lateral").toStdString());
    }
}

PlatformView::~PlatformView() {
    envelope_watcher_.waitForFinished();
}

QWidget* PlatformView::build_controls() {
    auto* controls = new QWidget(this);
    // Wraps onto a second line in a narrow column (the composer's, in Spanish) instead of widening it.
    auto* row = new FlowLayout(controls);
    camera_label_ = new QLabel(controls);
    row->addWidget(camera_label_);
    // In the order retranslate() names them.
    constexpr std::array presets{CameraPreset::kFront, CameraPreset::kSide, CameraPreset::kTop,
                                 CameraPreset::kFreeOrbit};
    for (std::size_t i = 0; i < presets.size(); ++i) {
        auto* button = new QPushButton(controls);
        button->setEnabled(renders_3d());
        connect(button, &QPushButton::clicked, this, [this, preset = presets[i]] { set_camera(preset); });
        row->addWidget(button);
        camera_buttons_[i] = button;
    }
    constexpr std::array camera_keys{KeyAction::kCameraFront, KeyAction::kCameraSide, KeyAction::kCameraTop,
                                     KeyAction::kCameraFreeOrbit};
    for (std::size_t i = 0; i < camera_keys.size(); ++i) {
        bind_keys(*camera_buttons_[i], camera_keys[i]);
    }
    row->add_gap(12);
    envelope_button_ = new QPushButton(controls);
    envelope_button_->setCheckable(true);
    envelope_button_->setEnabled(renders_3d());
    connect(envelope_button_, &QPushButton::toggled, this, &PlatformView::set_envelope_visible);
    bind_keys(*envelope_button_, KeyAction::kReachableEnvelope);
    row->addWidget(envelope_button_);
    return controls;
}

void PlatformView::set_mechanism(const kinematics::Mechanism& mechanism) {
    mechanism_ = mechanism;
    has_mechanism_ = true;
    envelope_ready_ = false;
    ++mechanism_generation_;
    if (scene_) {
        scene_->set_mechanism(mechanism);
        scene_->set_envelope({});
    }
    if (envelope_wanted_) {
        start_envelope_sweep();
    }
    set_commanded(commanded_.angles_deg);
}

void PlatformView::set_ankle_axis_height(double height_m) {
    if (height_m == ankle_axis_height_m_) {
        return;
    }
    ankle_axis_height_m_ = height_m;
    if (has_mechanism_) {
        show_poses();
    }
}

double PlatformView::ankle_axis_shift_m() const {
    if (!has_mechanism_ || !commanded_.finite) {
        return 0.0;
    }
    return kinematics::ankle_axis_shift(mechanism_, kinematics::radians(1.0) * commanded_.angles_deg,
                                        ankle_axis_height_m())
        .shift_norm_m();
}

void PlatformView::set_commanded(const Eigen::Vector3d& angles_deg) {
    if (!has_mechanism_) {
        return;
    }
    commanded_ = platform_frame(mechanism_, angles_deg);
    refresh();
}

void PlatformView::set_measured(const std::optional<Eigen::Vector3d>& angles_deg) {
    if (!has_mechanism_) {
        return;
    }
    measured_.reset();
    measured_note_ = MeasuredNote::kNone;
    if (angles_deg) {
        measured_ = platform_frame(mechanism_, *angles_deg);
    }
    refresh();
}

void PlatformView::set_measured_stale(const Eigen::Vector3d& last_reported_deg) {
    if (!has_mechanism_) {
        return;
    }
    measured_.reset();
    measured_note_ = MeasuredNote::kStale;
    stale_deg_ = last_reported_deg;
    refresh();
}

void PlatformView::set_measured_unknown() {
    if (!has_mechanism_) {
        return;
    }
    measured_.reset();
    measured_note_ = MeasuredNote::kUnknown;
    refresh();
}

QString PlatformView::status_text() const {
    return status_->text();
}

QString PlatformView::legs_summary(const PlatformFrame& frame) const {
    QStringList legs;
    for (std::size_t i = 0; i < frame.legs.size(); ++i) {
        legs << tr("leg %1 at %2 % of its stroke")
                    .arg(i + 1)
                    .arg(frame.legs[i].stroke_fraction * 100.0, 0, 'f', 0);
    }
    return legs.join(QStringLiteral(", "));
}

void PlatformView::set_pose_limits(const std::optional<clinic::PoseLimits>& limits) {
    if (limits == limits_) {
        return;
    }
    limits_ = limits;
    refresh();
}

void PlatformView::set_device_halted(const QString& sentence) {
    if (sentence == device_halted_) {
        return;
    }
    device_halted_ = sentence;
    refresh();
}

QStringList PlatformView::beyond_limits_lines() const {
    if (!limits_ || !has_mechanism_ || !commanded_.finite) {
        return {};
    }
    const Eigen::Vector3d& angles_deg = commanded_.angles_deg;
    const clinic::PoseVerdict judged =
        clinic::judge_pose(mechanism_, *limits_, foot_,
                           kinematics::angles_from_degrees(angles_deg.x(), angles_deg.y(), angles_deg.z()));
    QStringList lines;
    for (const clinic::RangeBreach& breach : judged.ranges) {
        const auto axis = static_cast<kinematics::Axis>(breach.axis);
        const QString range = describe_range(breach.range.min_deg, breach.range.max_deg);
        lines << (breach.pain_free ? tr("%1 is beyond the patient's pain-free range (%2: %3).")
                                   : tr("%1 is beyond the device's clinical range (%2: %3)."))
                     .arg(describe_angle(axis, breach.value_deg), movement_name(axis).toLower(), range);
    }
    if (judged.condition_number) {
        lines << tr(
            "Too close to a position where the platform loses control of a movement (a singular "
            "pose).");
    }
    return lines;
}

bool PlatformView::verdict_good() const {
    return device_halted_.isEmpty() && commanded_.check.valid() && beyond_limits_lines().isEmpty();
}

QStringList PlatformView::verdict_lines() const {
    QStringList lines;
    if (!device_halted_.isEmpty()) {
        lines << device_halted_;
    }
    if (!commanded_.check.valid()) {
        lines << tr("Not reachable.");
        for (const auto& violation : commanded_.check.violations) {
            lines << describe_violation(violation);
        }
        return lines;
    }
    const QStringList beyond = beyond_limits_lines();
    if (beyond.isEmpty()) {
        lines << tr("Reachable: %1.").arg(legs_summary(commanded_));
    } else {
        lines << tr("Not allowed: the platform can reach it, but validation would refuse it.") << beyond;
    }
    return lines;
}

namespace {

/// `line` broken at spaces into lines of at most `max_chars` (a longer word stays whole).
QStringList wrapped(const QString& line, int max_chars) {
    QStringList lines;
    QString current;
    for (const QString& word : line.split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
        if (!current.isEmpty() && current.size() + 1 + word.size() > max_chars) {
            lines << current;
            current.clear();
        }
        current += (current.isEmpty() ? QString() : QStringLiteral(" ")) + word;
    }
    if (!current.isEmpty()) {
        lines << current;
    }
    return lines;
}

// The picture's verdict is drawn in an 18 px bold font: about this many pixels a character, with margins.
constexpr double kVerdictPixelsPerChar = 11.0;
constexpr int kVerdictMarginPx = 24;

}  // namespace

QString PlatformView::picture_verdict() const {
    QStringList lines;
    if (commanded_.check.valid() && beyond_limits_lines().isEmpty()) {
        // Short: the status line below has every leg. A halted device is said first, in red.
        if (!device_halted_.isEmpty()) {
            lines << device_halted_;
        }
        double most_used = 0.0;
        for (const auto& leg : commanded_.legs) {
            most_used = std::max(most_used, leg.stroke_fraction);
        }
        lines << tr("Reachable: up to %1 % of the stroke in use").arg(most_used * 100.0, 0, 'f', 0);
    } else {
        lines = verdict_lines();
    }
    const int width_px = vtk_widget_ != nullptr ? vtk_widget_->width() : width();
    const int max_chars =
        std::max(24, static_cast<int>((width_px - kVerdictMarginPx) / kVerdictPixelsPerChar));
    QStringList wrapped_lines;
    for (const QString& line : lines) {
        wrapped_lines << wrapped(line, max_chars);
    }
    return wrapped_lines.join(QLatin1Char('\n'));
}

void PlatformView::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    if (scene_) {
        show_poses();  // the picture's verdict wraps to the new width
    }
}

QString PlatformView::verdict() const {
    return verdict_lines().join(QLatin1Char(' '));
}

void PlatformView::refresh() {
    show_poses();
    emit pose_checked(commanded_.check.valid(), verdict());
}

void PlatformView::show_poses() {
    const QString words = commanded_.finite ? pose_in_words(commanded_.angles_deg, foot_) : tr("No pose");
    QString text = words + QLatin1Char('\n') + verdict();
    if (measured_) {
        text += QLatin1Char('\n') + tr("Measured: %1").arg(pose_in_words(measured_->angles_deg, foot_));
    } else if (measured_note_ == MeasuredNote::kStale) {
        text +=
            QLatin1Char('\n') + tr("Measured: not current, the device is not reporting (its last report: %1)")
                                    .arg(pose_in_words(stale_deg_, foot_));
    } else if (measured_note_ == MeasuredNote::kUnknown) {
        text += QLatin1Char('\n') + tr("Measured: unknown, nothing reported since the platform last moved");
    }
    status_->setText(text);
    const bool good = verdict_good();
    status_->setStyleSheet(good ? QString() : QStringLiteral("QLabel { color: #b3261e; }"));
    if (scene_) {
        // The solid platform is where the device is; the ghost where it was asked to be.
        scene_->show_pose(measured_ ? *measured_ : commanded_, picture_verdict().toStdString(), good);
        scene_->show_ghost(measured_ ? std::optional<PlatformFrame>(commanded_) : std::nullopt);
        // The ankle's axis of the solid platform, where the foot is.
        const PlatformFrame& shown = measured_ ? *measured_ : commanded_;
        if (shown.finite) {
            const kinematics::AnkleAxisShift ankle = kinematics::ankle_axis_shift(
                mechanism_, kinematics::radians(1.0) * shown.angles_deg, ankle_axis_height_m());
            scene_->show_ankle_axis(
                ankle.neutral_m, ankle.displaced_m,
                tr("ankle axis %1 cm off").arg(ankle.shift_norm_m() * 100.0, 0, 'f', 1).toStdString());
        }
        vtk_widget_->request_render();
    }
}

void PlatformView::set_camera(CameraPreset preset) {
    if (scene_) {
        scene_->apply_camera(preset);
        vtk_widget_->request_render();
    }
}

void PlatformView::set_envelope_visible(bool visible) {
    envelope_wanted_ = visible;
    if (envelope_button_->isChecked() != visible) {
        envelope_button_->setChecked(visible);  // re-enters once through toggled
        return;
    }
    if (!scene_) {
        return;
    }
    if (visible && !envelope_ready_ && has_mechanism_) {
        start_envelope_sweep();
    }
    scene_->set_envelope_visible(visible && envelope_ready_);
    vtk_widget_->request_render();
}

void PlatformView::start_envelope_sweep() {
    if (!scene_ || envelope_watcher_.isRunning()) {
        return;
    }
    envelope_button_->setEnabled(false);
    envelope_generation_ = mechanism_generation_;
    envelope_watcher_.setFuture(QtConcurrent::run(toe_envelope, mechanism_, scene_->toe_on_platform_m()));
}

QImage PlatformView::render_frame() {
    if (!vtk_widget_) {
        return {};
    }
    return vtk_widget_->render_now();
}

}  // namespace talus::ui
