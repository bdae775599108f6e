#include "view3d/view_screen.hpp"

#include <stdexcept>

#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "common/clinical_labels.hpp"
#include "common/dialog_guard.hpp"
#include "common/key_bindings.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/trajectory.hpp"
#include "view3d/platform_view.hpp"
#include "view3d/playback_bar.hpp"
#include "view3d/pose_playback.hpp"

namespace talus::ui {

ViewScreen::ViewScreen(QWidget* parent)
    : QWidget(parent),
      view_(new PlatformView(this)),
      playback_(new PosePlayback(this)),
      bar_(new PlaybackBar(playback_, this)),
      title_(new QLabel(this)),
      title_words_(title_),
      open_(new QPushButton(this)) {
    auto* layout = new QHBoxLayout(this);
    auto* left = new QVBoxLayout;
    auto* title_row = new QHBoxLayout;
    title_->setObjectName(QStringLiteral("view_title"));
    title_->setWordWrap(true);
    title_words_.show(
        [] { return tr("No plan loaded: set the pose by hand, or open a plan to play it back."); });
    bind_keys(*open_, KeyAction::kOpenPlanIn3d);
    connect(open_, &QPushButton::clicked, this, [this] {
        if (!dialog_may_open()) {
            show_title_problem(no_dialog_now_text);
            return;
        }
        const QString path = QFileDialog::getOpenFileName(this, tr("Open a session plan"), QString(),
                                                          tr("Session plans (*.json);;All files (*)"));
        if (!path.isEmpty()) {
            open_plan_file(path);
        }
    });
    title_row->addWidget(title_, 1);
    title_row->addWidget(open_);
    left->addLayout(title_row);
    left->addWidget(view_, 1);
    left->addWidget(bar_);
    layout->addLayout(left, 1);
    layout->addWidget(build_pose_controls());

    connect(playback_, &PosePlayback::pose_changed, this, &ViewScreen::show_pose);
    connect(playback_, &PosePlayback::measured_changed, view_, &PlatformView::set_measured);
    retranslate();
}

void ViewScreen::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void ViewScreen::retranslate() {
    title_words_.reword();
    open_->setText(tr("&Open plan…"));
    pose_group_->setTitle(tr("Pose"));
    for (int axis : {kinematics::kTheta, kinematics::kPhi, kinematics::kPsi}) {
        const auto a = static_cast<kinematics::Axis>(axis);
        QDoubleSpinBox* box = angle_box(axis);
        box->setToolTip(tr("Positive: %1. Negative: %2.").arg(positive_movement(a), negative_movement(a)));
        if (auto* label = qobject_cast<QLabel*>(pose_form_->labelForField(box))) {
            label->setText(movement_name(a));
        }
    }
    neutral_->setText(tr("&Neutral"));
    hint_->setText(tr("Positive values: dorsiflexion, eversion, abduction."));
}

QWidget* ViewScreen::build_pose_controls() {
    auto* group = new QGroupBox(this);
    pose_group_ = group;
    auto* form = new QFormLayout(group);
    pose_form_ = form;
    for (int axis : {kinematics::kTheta, kinematics::kPhi, kinematics::kPsi}) {
        auto* box = new QDoubleSpinBox(group);
        const auto a = static_cast<kinematics::Axis>(axis);
        box->setRange(-90.0, 90.0);
        box->setDecimals(1);
        box->setSingleStep(1.0);
        box->setSuffix(QStringLiteral("°"));
        box->setObjectName(QStringLiteral("angle_%1").arg(axis));
        connect(box, &QDoubleSpinBox::valueChanged, this, &ViewScreen::set_pose_by_hand);
        angle_boxes_[static_cast<std::size_t>(axis)] = box;
        form->addRow(movement_name(a), box);
    }
    neutral_ = new QPushButton(group);
    bind_keys(*neutral_, KeyAction::kNeutralPose);
    connect(neutral_, &QPushButton::clicked, this, [this] {
        for (auto* box : angle_boxes_) {
            box->setValue(0.0);
        }
    });
    form->addRow(neutral_);
    hint_ = new QLabel(group);
    hint_->setWordWrap(true);
    form->addRow(hint_);
    group->setMaximumWidth(340);
    return group;
}

void ViewScreen::set_mechanism(const kinematics::Mechanism& mechanism) {
    mechanism_ = mechanism;
    view_->set_mechanism(mechanism);
}

void ViewScreen::set_foot(kinematics::FootSide side) {
    foot_ = side;
    view_->set_foot(side);
}

void ViewScreen::set_trajectory(std::vector<TimedPose> samples, const QString& title) {
    playback_->set_samples(std::move(samples));
    title_->setStyleSheet(QString());
    title_words_.show([title, duration = format_playback_time(playback_->duration_s())] {
        return tr("%1 · %2 long").arg(title, duration);
    });
}

bool ViewScreen::open_plan_file(const QString& path) {
    try {
        const sessions::SessionPlan plan = sessions::load_plan(path.toStdString());
        const sessions::Trajectory trajectory = sessions::expand_plan(plan, mechanism_, foot_);
        set_trajectory(timed_poses(trajectory), QString::fromStdString(plan.name));
        return true;
    } catch (const std::exception& error) {
        show_title_problem([path, why = QString::fromStdString(error.what())] {
            return tr("Could not open %1: %2").arg(path, why);
        });
        return false;
    }
}

void ViewScreen::show_title_problem(Wording wording) {
    title_->setStyleSheet(QStringLiteral("QLabel { color: #b3261e; }"));
    title_words_.show(std::move(wording));
}

void ViewScreen::show_pose(const Eigen::Vector3d& angles_deg) {
    // The hand controls follow the playback; their own signals must not stop it.
    showing_playback_ = true;
    const Eigen::Vector3d clinical_deg = kinematics::clinical_angles(angles_deg, foot_);
    for (int axis = 0; axis < 3; ++axis) {
        angle_box(axis)->setValue(clinical_deg[axis]);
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
    view_->set_commanded(kinematics::platform_angles(
        Eigen::Vector3d(angle_box(0)->value(), angle_box(1)->value(), angle_box(2)->value()), foot_));
}

}  // namespace talus::ui
