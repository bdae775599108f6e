#include "run/jog_panel.hpp"

#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QStackedWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "common/key_bindings.hpp"
#include "talus/clinic/clinic.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/device/streaming/jog.hpp"
#include "talus/kinematics/foot_side.hpp"

namespace talus::ui {
namespace {

using clinic::JogDirection;

QString direction_text(JogDirection direction) {
    switch (direction) {
        case JogDirection::kDorsiflexion:
            return JogPanel::tr("▲ Dorsiflexion");
        case JogDirection::kPlantarflexion:
            return JogPanel::tr("▼ Plantarflexion");
        case JogDirection::kEversion:
            return JogPanel::tr("▶ Eversion");
        case JogDirection::kInversion:
            return JogPanel::tr("◀ Inversion");
        case JogDirection::kAbduction:
            return JogPanel::tr("⇞ Abduction");
        case JogDirection::kAdduction:
            return JogPanel::tr("⇟ Adduction");
    }
    return {};
}

KeyAction key_action(JogDirection direction) {
    switch (direction) {
        case JogDirection::kDorsiflexion:
            return KeyAction::kJogDorsiflexion;
        case JogDirection::kPlantarflexion:
            return KeyAction::kJogPlantarflexion;
        case JogDirection::kEversion:
            return KeyAction::kJogEversion;
        case JogDirection::kInversion:
            return KeyAction::kJogInversion;
        case JogDirection::kAbduction:
            return KeyAction::kJogAbduction;
        case JogDirection::kAdduction:
            return KeyAction::kJogAdduction;
    }
    return KeyAction::kJogDorsiflexion;
}

std::size_t index_of(JogDirection direction) {
    return static_cast<std::size_t>(direction);
}

}  // namespace

JogPanel::JogPanel(clinic::Clinic& clinic, clinic::RunService& runs, QWidget* parent)
    : QGroupBox(parent), clinic_(clinic), runs_(runs) {
    jog_ = new QPushButton(this);
    bind_keys(*jog_, KeyAction::kJog);
    speed_ = new QDoubleSpinBox(this);
    speed_->setRange(1.0, device::kMaxJogAngularSpeed_deg_s);
    speed_->setDecimals(0);
    speed_->setValue(5.0);
    speed_->setSuffix(QStringLiteral("°/s"));
    home_first_ = new QCheckBox(this);
    mark_ = new QPushButton(this);
    save_ = new QPushButton(this);
    service_ = new QCheckBox(this);
    status_ = new QLabel(this);
    status_->setWordWrap(true);
    status_words_ = WordedLabel(status_, true);
    repeat_ = new QTimer(this);
    repeat_->setInterval(kRepeatMs);
    pads_ = new QStackedWidget(this);
    pads_->addWidget(build_directions());
    pads_->addWidget(build_service());

    // Narrow enough to sit beside the checklist and the pain panel at 1024 pixels, in either language.
    auto* top = new QHBoxLayout();
    top->setSpacing(4);
    top->addWidget(jog_);
    top->addWidget(speed_);
    top->addWidget(home_first_, 1);
    auto* bottom = new QHBoxLayout();
    bottom->setSpacing(4);
    bottom->addWidget(mark_);
    bottom->addWidget(save_);
    bottom->addWidget(service_, 1);
    auto* layout = new QVBoxLayout(this);
    layout->setSpacing(4);  // and short enough for 768 pixels beside them
    layout->addLayout(top);
    layout->addWidget(pads_);
    layout->addLayout(bottom);
    layout->addWidget(status_, 1);

    connect(jog_, &QPushButton::clicked, this, [this] {
        if (runs_.jogging()) {
            runs_.stop();
        } else {
            emit jog_requested(speed_->value(), home_first_->isChecked());
        }
    });
    connect(mark_, &QPushButton::clicked, this, &JogPanel::mark_where_the_foot_is);
    connect(save_, &QPushButton::clicked, this, &JogPanel::save);
    connect(service_, &QCheckBox::toggled, pads_, &QStackedWidget::setCurrentIndex);
    connect(repeat_, &QTimer::timeout, this, [this] {
        if (held_ && !held_()) {
            release();
        }
        show_held();
    });
    connect(&clinic_, &clinic::Clinic::patient_changed, this, [this] {
        if (!runs_.jogging()) {
            status_words_.clear();  // said of the patient before
        }
    });
    qApp->installEventFilter(this);
    retranslate();
    show_marks();
    update_buttons();
}

JogPanel::~JogPanel() {
    qApp->removeEventFilter(this);
}

QWidget* JogPanel::build_directions() {
    auto* box = new QWidget(this);
    auto* grid = new QGridLayout(box);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setHorizontalSpacing(4);
    grid->setVerticalSpacing(4);
    for (const JogDirection direction : clinic::kJogDirections) {
        DirectionRow& row = rows_[index_of(direction)];
        row.hold = new QPushButton(box);
        row.hold->setFocusPolicy(Qt::NoFocus);  // held with the mouse or its key, never by Space
        row.marked = new QLabel(box);
        row.marked->setMinimumWidth(row.marked->fontMetrics().horizontalAdvance(QStringLiteral("-00.0°")));
        // Two directions of one axis side by side: the axis on a row, each direction with its mark.
        const int grid_row = clinic::jog_axis(direction) == 1 ? 0 : clinic::jog_axis(direction) == 2 ? 1 : 2;
        const int column = clinic::jog_sign(direction) > 0 ? 0 : 2;
        grid->addWidget(row.hold, grid_row, column);
        grid->addWidget(row.marked, grid_row, column + 1);
        connect(row.hold, &QPushButton::pressed, this, [this, direction] { hold_direction(direction); });
        connect(row.hold, &QPushButton::released, this, &JogPanel::release);
    }
    return box;
}

QWidget* JogPanel::build_service() {
    auto* box = new QWidget(this);
    auto* grid = new QGridLayout(box);
    grid->setContentsMargins(0, 0, 0, 0);
    for (int leg = 0; leg < 3; ++leg) {
        for (const int direction : {+1, -1}) {
            auto* button = new QPushButton(box);
            button->setFocusPolicy(Qt::NoFocus);
            actuators_[static_cast<std::size_t>(leg * 2 + (direction > 0 ? 0 : 1))] = button;
            grid->addWidget(button, leg, direction > 0 ? 0 : 1);
            connect(button, &QPushButton::pressed, this, [this, leg, direction] {
                hold([this, leg, direction] { return runs_.jog_actuator(leg, direction); });
            });
            connect(button, &QPushButton::released, this, &JogPanel::release);
        }
    }
    return box;
}

QPushButton* JogPanel::direction_button(JogDirection direction) const {
    return rows_[index_of(direction)].hold;
}

QLabel* JogPanel::mark_label(JogDirection direction) const {
    return rows_[index_of(direction)].marked;
}

QPushButton* JogPanel::actuator_button(int leg, int direction) const {
    return actuators_[static_cast<std::size_t>(leg * 2 + (direction > 0 ? 0 : 1))];
}

void JogPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QGroupBox::changeEvent(event);
}

void JogPanel::retranslate() {
    setTitle(tr("Jog and measure the range"));
    speed_->setAccessibleName(tr("Jog speed"));
    speed_->setToolTip(tr("Jog speed: how fast a held direction turns the foot"));
    home_first_->setText(tr("Home first if needed"));
    home_first_->setToolTip(
        tr("Only with the foot off the platform: a device that is not homed and holding is reset and homed "
           "before the jog. Leave this off with the foot strapped."));
    for (const JogDirection direction : clinic::kJogDirections) {
        DirectionRow& row = rows_[index_of(direction)];
        row.hold->setText(direction_text(direction));
        row.hold->setToolTip(tr("Hold to move (%1 while the jog runs); let go to stop.")
                                 .arg(keys_text(key_binding(key_action(direction)))));
    }
    mark_->setText(tr("Mark"));
    mark_->setToolTip(tr("Where the patient says stop: the measured angle becomes the limit of the direction "
                         "being jogged (%1)")
                          .arg(keys_text(key_binding(KeyAction::kMarkRange))));
    save_->setText(tr("Save as assessment"));
    save_->setToolTip(tr("Record the marks as the patient's range of motion, measured on the device"));
    service_->setText(tr("Service"));
    service_->setToolTip(tr("One actuator at a time, for service, in place of the foot's directions"));
    for (int leg = 0; leg < 3; ++leg) {
        actuator_button(leg, +1)->setText(tr("Actuator %1 longer").arg(leg + 1));
        actuator_button(leg, -1)->setText(tr("Actuator %1 shorter").arg(leg + 1));
    }
    status_words_.reword();
    update_buttons();
}

void JogPanel::update_buttons() {
    const bool jogging = runs_.jogging();
    const bool moving_allowed = jogging && runs_.state() == device::StreamerState::kJogging;
    const bool may_start = !runs_.device_active() && !runs_.awaiting_acknowledge() &&
                           !clinic_.run_blocked() && clinic_.patient().has_value() &&
                           clinic_.store() != nullptr;
    jog_->setText(jogging ? tr("End &jog") : tr("&Jog"));
    jog_->setEnabled(jogging || may_start);
    speed_->setEnabled(!runs_.device_active());
    home_first_->setEnabled(!runs_.device_active());
    for (const DirectionRow& row : rows_) {
        row.hold->setEnabled(moving_allowed);
    }
    mark_->setEnabled(moving_allowed && last_direction_.has_value());
    for (QPushButton* button : actuators_) {
        button->setEnabled(moving_allowed);
    }
    save_->setEnabled(!runs_.range_measurement().empty() && clinic_.patient().has_value() &&
                      clinic_.store() != nullptr);
    if (!moving_allowed && held_) {
        release();
    }
}

void JogPanel::hold(std::function<bool()> say) {
    held_ = std::move(say);
    if (!held_()) {
        held_ = nullptr;
        return;
    }
    repeat_->start();
}

void JogPanel::release() {
    held_ = nullptr;
    repeat_->stop();
    runs_.end_jog_move();
    show_held();
}

void JogPanel::hold_direction(JogDirection direction) {
    last_direction_ = direction;
    hold([this, direction] { return runs_.jog(direction); });
    update_buttons();
}

void JogPanel::mark_where_the_foot_is() {
    if (!last_direction_) {
        return;
    }
    const clinic::MeasuredPose measured = runs_.measured_pose();
    JogDirection direction = *last_direction_;
    if (measured.fresh() && measured.angles_rad && runs_.jog_request()) {
        const int axis = clinic::jog_axis(direction);
        const double clinical_rad =
            kinematics::clinical_angles(*measured.angles_rad, runs_.jog_request()->side)[axis];
        direction = clinic::jog_direction_for(axis, clinical_rad);
    }
    mark(direction);
}

void JogPanel::mark(JogDirection direction) {
    const QString problem = runs_.mark_range(direction);
    if (!problem.isEmpty()) {
        status_words_.show(fixed_wording(problem));
        return;
    }
    const double marked_deg = *runs_.range_measurement().mark_deg(direction);
    status_words_.show([direction, marked_deg] {
        return tr("%1: marked at %2° (measured).")
            .arg(direction_text(direction).mid(2))
            .arg(marked_deg, 0, 'f', 1);
    });
    show_marks();
    update_buttons();
}

void JogPanel::save() {
    if (!clinic_.patient() || clinic_.store() == nullptr) {
        return;
    }
    QString problem;
    const std::optional<sessions::RomAssessment> saved =
        runs_.save_range_measurement(*clinic_.store(), *clinic_.patient(), {}, &problem);
    if (!saved) {
        status_words_.show(fixed_wording(problem));
        return;
    }
    const double speed = saved->origin.jog_speed_deg_s.value_or(0.0);
    status_words_.show([speed] {
        return tr("Recorded as the patient's range of motion, measured on the device at %1°/s. Plans for "
                  "this patient are now checked against it.")
            .arg(speed, 0, 'f', 0);
    });
    clinic_.notify_assessments_changed();
    show_marks();
    update_buttons();
}

void JogPanel::show_marks() {
    for (const JogDirection direction : clinic::kJogDirections) {
        const std::optional<double> marked = runs_.range_measurement().mark_deg(direction);
        rows_[index_of(direction)].marked->setText(marked ? QStringLiteral("%1°").arg(*marked, 0, 'f', 1)
                                                          : QStringLiteral("—"));
    }
}

void JogPanel::show_held() {
    const QString held = held_ ? runs_.jog_held_words() : QString();
    if (!held.isEmpty()) {
        status_words_.show([this] { return runs_.jog_held_words(); });
    }
}

void JogPanel::jog_ended() {
    if (held_) {
        held_ = nullptr;
        repeat_->stop();
    }
    update_buttons();
}

void JogPanel::show_status(Wording wording) {
    status_words_.show(std::move(wording));
}

std::optional<JogDirection> JogPanel::direction_for_key(int key) const {
    for (const JogDirection direction : clinic::kJogDirections) {
        if (key_binding(key_action(direction)).keys[0].key() == key) {
            return direction;
        }
    }
    return std::nullopt;
}

bool JogPanel::eventFilter(QObject* watched, QEvent* event) {
    const bool key_event = event->type() == QEvent::KeyPress || event->type() == QEvent::KeyRelease;
    if (!key_event || !runs_.jogging() || !isVisible() || !window()->isActiveWindow()) {
        return QGroupBox::eventFilter(watched, event);
    }
    const auto* key = static_cast<QKeyEvent*>(event);
    if (QKeySequence(key->keyCombination()) == key_binding(KeyAction::kMarkRange).keys) {
        if (event->type() == QEvent::KeyPress && !key->isAutoRepeat()) {
            mark_where_the_foot_is();
        }
        return true;
    }
    if (key->modifiers() & ~Qt::KeypadModifier) {
        return QGroupBox::eventFilter(watched, event);
    }
    const std::optional<JogDirection> direction = direction_for_key(key->key());
    if (!direction) {
        return QGroupBox::eventFilter(watched, event);
    }
    // While a jog runs its keys are the jog's, wherever the focus is (as Space is the emergency stop's).
    if (!key->isAutoRepeat()) {
        if (event->type() == QEvent::KeyPress) {
            if (runs_.state() == device::StreamerState::kJogging) {
                hold_direction(*direction);
            }
        } else {
            release();
        }
    }
    return true;
}

}  // namespace talus::ui
