#include "talus/ui/view_screen.hpp"

#include <stdexcept>

#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/trajectory.hpp"
#include "talus/ui/clinical_labels.hpp"
#include "talus/ui/platform_view.hpp"
#include "talus/ui/playback_bar.hpp"
#include "talus/ui/pose_playback.hpp"

namespace talus::ui {

ViewScreen::ViewScreen(QWidget* parent)
    : QWidget(parent),
      view_(new PlatformView(this)),
      playback_(new PosePlayback(this)),
      bar_(new PlaybackBar(playback_, this)),
      title_(new QLabel(this)) {
    auto* layout = new QHBoxLayout(this);
    auto* left = new QVBoxLayout;
    auto* title_row = new QHBoxLayout;
    title_->setObjectName(QStringLiteral("view_title"));
    title_->setWordWrap(true);
    title_->setText(tr("No plan loaded: set the pose by hand, or open a plan to play it back."));
    auto* open = new QPushButton(tr("Open plan…"), this);
    connect(open, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open a session plan"), QString(),
                                                          tr("Session plans (*.json);;All files (*)"));
        if (!path.isEmpty()) {
            open_plan_file(path);
        }
    });
    title_row->addWidget(title_, 1);
    title_row->addWidget(open);
    left->addLayout(title_row);
    left->addWidget(view_, 1);
    left->addWidget(bar_);
    layout->addLayout(left, 1);
    layout->addWidget(build_pose_controls());

    connect(playback_, &PosePlayback::pose_changed, this, &ViewScreen::show_pose);
    connect(playback_, &PosePlayback::measured_changed, view_, &PlatformView::set_measured);
}

QWidget* ViewScreen::build_pose_controls() {
    auto* group = new QGroupBox(tr("Pose"), this);
    auto* form = new QFormLayout(group);
    for (int axis : {kinematics::kTheta, kinematics::kPhi, kinematics::kPsi}) {
        auto* box = new QDoubleSpinBox(group);
        const auto a = static_cast<kinematics::Axis>(axis);
        box->setRange(-90.0, 90.0);
        box->setDecimals(1);
        box->setSingleStep(1.0);
        box->setSuffix(QStringLiteral("°"));
        box->setToolTip(tr("Positive: %1. Negative: %2.").arg(positive_movement(a), negative_movement(a)));
        box->setObjectName(QStringLiteral("angle_%1").arg(axis));
        connect(box, &QDoubleSpinBox::valueChanged, this, &ViewScreen::set_pose_by_hand);
        angle_boxes_[static_cast<std::size_t>(axis)] = box;
        form->addRow(movement_name(a), box);
    }
    auto* neutral = new QPushButton(tr("Neutral"), group);
    connect(neutral, &QPushButton::clicked, this, [this] {
        for (auto* box : angle_boxes_) {
            box->setValue(0.0);
        }
    });
    form->addRow(neutral);
    auto* hint = new QLabel(tr("Positive values: dorsiflexion, eversion, abduction."), group);
    hint->setWordWrap(true);
    form->addRow(hint);
    group->setMaximumWidth(340);
    return group;
}

void ViewScreen::set_mechanism(const kinematics::Mechanism& mechanism) {
    mechanism_ = mechanism;
    view_->set_mechanism(mechanism);
}

void ViewScreen::set_trajectory(std::vector<TimedPose> samples, const QString& title) {
    playback_->set_samples(std::move(samples));
    title_->setStyleSheet(QString());
    title_->setText(tr("%1 · %2 long").arg(title, format_playback_time(playback_->duration_s())));
}

bool ViewScreen::open_plan_file(const QString& path) {
    try {
        const sessions::SessionPlan plan = sessions::load_plan(path.toStdString());
        const sessions::Trajectory trajectory = sessions::expand_plan(plan, mechanism_);
        set_trajectory(timed_poses(trajectory), QString::fromStdString(plan.name));
        return true;
    } catch (const std::exception& error) {
        title_->setStyleSheet(QStringLiteral("QLabel { color: #b3261e; }"));
        title_->setText(tr("Could not open %1: %2").arg(path, QString::fromStdString(error.what())));
        return false;
    }
}

void ViewScreen::show_pose(const Eigen::Vector3d& angles_deg) {
    // The hand controls follow the playback; their own signals must not stop it.
    showing_playback_ = true;
    for (int axis = 0; axis < 3; ++axis) {
        angle_box(axis)->setValue(angles_deg[axis]);
    }
    showing_playback_ = false;
    view_->set_commanded(angles_deg);
}

void ViewScreen::set_pose_by_hand() {
    if (showing_playback_) {
        return;
    }
    playback_->pause();
    view_->set_measured(std::nullopt);
    view_->set_commanded({angle_box(0)->value(), angle_box(1)->value(), angle_box(2)->value()});
}

}  // namespace talus::ui
