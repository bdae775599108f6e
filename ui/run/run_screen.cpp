#include "run/run_screen.hpp"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QFontMetrics>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSerialPortInfo>
#include <QSplitter>
#include <QStringList>
#include <QTimer>
#include <QVBoxLayout>

#include "charts/leg_length_chart.hpp"
#include "common/elided_label.hpp"
#include "common/exercise_wording.hpp"
#include "common/key_bindings.hpp"
#include "common/run_wording.hpp"
#include "common/split_on_first_show.hpp"
#include "run/acknowledge_panel.hpp"
#include "run/fault_banner.hpp"
#include "run/jog_panel.hpp"
#include "run/pain_panel.hpp"
#include "run/pre_session_checklist.hpp"
#include "run/speed_control.hpp"
#include "talus/clinic/clinic.hpp"
#include "talus/clinic/plan_document.hpp"
#include "talus/clinic/run_request.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/device/streaming/streamer.hpp"
#include "talus/device/streaming/streamer_state.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/run_event_code.hpp"
#include "view3d/platform_view.hpp"

namespace talus::ui {

namespace {
/// The same exercises and settings, whoever the plan was written for (the run plan carries the patient's
/// code, the composer's may not yet).
bool same_content(sessions::SessionPlan a, sessions::SessionPlan b) {
    a.patient_code.reset();
    b.patient_code.reset();
    return sessions::plan_to_json(a) == sessions::plan_to_json(b);
}

constexpr int kLiveRefreshMs = 33;  // 30 updates a second: smooth enough, light on a shared machine
// The emergency stop is never smaller than this, whatever its words, and grows only with its words.
constexpr int kEmergencyStopMinWidthPx = 240;
constexpr int kEmergencyStopMinHeightPx = 96;
constexpr int kEmergencyStopPaddingPx = 16;
constexpr int kEmergencyStopPointSize = 16;
// Status lines wrap rather than widen the window, down to this width.
constexpr int kStatusMinWidthPx = 160;

QString state_text(device::StreamerState state) {
    using device::StreamerState;
    switch (state) {
        case StreamerState::kIdle:
            return RunScreen::tr("Ready");
        case StreamerState::kConnecting:
            return RunScreen::tr("Connecting to the device…");
        case StreamerState::kHoming:
            return RunScreen::tr("Homing…");
        case StreamerState::kLeadIn:
            return RunScreen::tr("Moving to the first pose…");
        case StreamerState::kPlaying:
            return RunScreen::tr("Running");
        case StreamerState::kPausing:
            return RunScreen::tr("Pausing…");
        case StreamerState::kPaused:
            return RunScreen::tr("Paused");
        case StreamerState::kResuming:
            return RunScreen::tr("Resuming…");
        case StreamerState::kStopping:
            return RunScreen::tr("Stopping: returning to neutral…");
        case StreamerState::kJogging:
            return RunScreen::tr("Jogging: hold a direction to move");
        case StreamerState::kFinished:
            return RunScreen::tr("Finished");
    }
    return {};
}

Eigen::Vector3d degrees_of(const kinematics::Angles& radians) {
    return radians * (180.0 / std::numbers::pi);
}

}  // namespace

RunScreen::RunScreen(clinic::Clinic& clinic, clinic::RunService& runs, QWidget* parent)
    : QWidget(parent), clinic_(clinic), runs_(runs) {
    live_timer_ = new QTimer(this);
    live_timer_->setInterval(kLiveRefreshMs);
    banner_ = new FaultBanner(this);
    acknowledge_ = new AcknowledgePanel(this);
    checklist_ = new PreSessionChecklistPanel(clinic_, this);
    pain_panel_ = new PainPanel(clinic_, runs_, this);
    jog_panel_ = new JogPanel(clinic_, runs_, this);
    view_ = new PlatformView(this);
    view_->set_mechanism(clinic_.mechanism());
    chart_ = new LegLengthChart(this);
    chart_->set_stroke_limits(clinic_.profile().stroke_min_m, clinic_.profile().stroke_max_m);

    auto* live = new QSplitter(Qt::Horizontal, this);
    live->addWidget(view_);
    live->addWidget(chart_);
    // Shared out when first shown: stretch factors alone leave the chart its narrow size hint on a wide
    // screen, a thin column beside a huge 3D view.
    split_on_first_show(*live, {3, 2});

    // The controls and the EMERGENCY STOP first, where nothing that appears can push them: what a stop or a
    // fault brings (the banner, the acknowledge panel) appears below them, in a body that scrolls when it
    // needs more than the screen has, so that it never grows the window nor moves the stop.
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(build_controls());
    body_ = new QScrollArea(this);
    body_->setObjectName(QStringLiteral("runBody"));
    body_->setFrameShape(QFrame::NoFrame);
    body_->setWidgetResizable(true);
    body_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* body = new QWidget(body_);
    auto* body_layout = new QVBoxLayout(body);
    body_layout->setContentsMargins(0, 0, 0, 0);
    body_layout->addWidget(banner_);
    body_layout->addWidget(acknowledge_);
    auto* before_and_during = new QHBoxLayout();
    before_and_during->addWidget(checklist_, 1);
    before_and_during->addWidget(pain_panel_, 1);
    before_and_during->addWidget(jog_panel_, 2);
    body_layout->addLayout(before_and_during);
    connect(jog_panel_, &JogPanel::jog_requested, this, &RunScreen::start_jog);
    body_layout->addWidget(live, 1);
    body_->setWidget(body);
    layout->addWidget(body_, 1);
    connect(checklist_, &PreSessionChecklistPanel::changed, this, &RunScreen::update_buttons);
    connect(&clinic_, &clinic::Clinic::patients_changed, this, &RunScreen::update_buttons);

    connect(&runs_, &clinic::RunService::state_changed, this, &RunScreen::show_state);
    connect(&runs_, &clinic::RunService::finished, this, &RunScreen::show_ending);
    connect(&runs_, &clinic::RunService::homed, this, [this](const QString& firmware) {
        live_timer_->stop();
        // Homing leaves the legs at the neutral pose's lengths (the device model's home).
        view_->set_commanded(Eigen::Vector3d::Zero());
        show_measurement();
        state_words_.show([firmware] { return tr("Homed (%1). Ready to start.").arg(firmware); });
        update_buttons();
    });
    connect(&runs_, &clinic::RunService::home_failed, this, [this](const QString& why) {
        live_timer_->stop();
        show_measurement();
        banner_->show_fault([why] { return tr("Homing failed: %1.").arg(why); },
                            [] { return tr("Nothing was recorded; no run was started."); });
        state_words_.show([] { return tr("Not homed"); });
        update_buttons();
    });
    connect(&runs_, &clinic::RunService::latch_changed, this, &RunScreen::show_latch);
    connect(acknowledge_, &AcknowledgePanel::acknowledged, this, [this] {
        runs_.acknowledge();
        state_words_.show([] { return tr("Acknowledged: Home or Start when the patient is ready."); });
    });
    connect(live_timer_, &QTimer::timeout, this, &RunScreen::show_live);
    connect(&clinic_, &clinic::Clinic::run_plan_changed, this, &RunScreen::show_plan);
    connect(&clinic_, &clinic::Clinic::patient_changed, this, &RunScreen::show_plan);
    connect(&clinic_, &clinic::Clinic::patient_changed, this, &RunScreen::preselect_foot);
    connect(&clinic_, &clinic::Clinic::run_block_changed, this, &RunScreen::show_run_block);
    connect(&clinic_, &clinic::Clinic::profile_changed, this, [this] {
        view_->set_mechanism(clinic_.mechanism());
        view_->set_pose_limits(clinic_.pose_limits());
        chart_->set_stroke_limits(clinic_.profile().stroke_min_m, clinic_.profile().stroke_max_m);
        show_profile_change();
    });
    // "Reachable" means what validation accepts for this patient, as in the composer.
    view_->set_pose_limits(clinic_.pose_limits());
    connect(&clinic_, &clinic::Clinic::patient_changed, this,
            [this] { view_->set_pose_limits(clinic_.pose_limits()); });
    connect(&clinic_, &clinic::Clinic::assessments_changed, this,
            [this] { view_->set_pose_limits(clinic_.pose_limits()); });
    refresh_ports();
    preselect_foot();
    show_plan();
    show_run_block();
    show_latch();
    show_measurement();
    retranslate();
}

void RunScreen::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void RunScreen::retranslate() {
    device_->setToolTip(tr("sim: the simulated platform; serial:PATH: a controller on a serial port"));
    device_->setItemData(0, tr("The simulated platform"), Qt::ToolTipRole);
    device_label_->setText(tr("Device"));
    // The label is the combo's buddy: its mnemonic takes the focus to it, the arrow keys choose.
    foot_label_->setText(tr("F&oot on the platform"));
    foot_->setItemText(0, tr("Choose…"));
    foot_->setItemText(1, tr("Left foot"));
    foot_->setItemText(2, tr("Right foot"));
    show_foot();
    find_ports_->setText(tr("&Find ports"));
    home_->setText(tr("&Home"));
    start_->setText(tr("&Start"));
    pause_->setText(tr("&Pause"));
    resume_->setText(tr("&Resume"));
    stop_->setText(tr("S&top"));
    emergency_stop_->setText(tr("EMERGENCY STOP\n(Space or Esc)"));
    size_emergency_stop();
    // Words only: the session, the live timer and the plot go on as they were.
    show_plan();
    state_words_.reword();
    exercise_words_.reword();
    repetition_words_.reword();
    time_left_words_.reword();
    show_measurement();
    show_latch();  // the halted verdict in the 3D view, in the new language
}

void RunScreen::size_emergency_stop() {
    const QSize text =
        QFontMetrics(emergency_stop_->font()).size(Qt::TextShowMnemonic, emergency_stop_->text());
    emergency_stop_->setFixedSize(
        std::max(kEmergencyStopMinWidthPx, text.width() + 2 * kEmergencyStopPaddingPx),
        std::max(kEmergencyStopMinHeightPx, text.height() + 2 * kEmergencyStopPaddingPx));
}

QWidget* RunScreen::build_controls() {
    auto* box = new QWidget(this);
    device_ = new QComboBox(box);
    device_->setEditable(true);  // a pseudo-terminal (talus-devsim) is typed as serial:/dev/pts/N
    device_label_ = new QLabel(box);
    find_ports_ = new QPushButton(box);
    foot_label_ = new QLabel(box);
    foot_ = new QComboBox(box);
    // The words are set by retranslate(); the data is the side (none for "Choose…").
    foot_->addItem(QString());
    foot_->addItem(QString(), static_cast<int>(kinematics::FootSide::kLeft));
    foot_->addItem(QString(), static_cast<int>(kinematics::FootSide::kRight));
    foot_label_->setBuddy(foot_);
    patient_ = new ElidedLabel(box);
    plan_ = new QLabel(box);
    plan_->setWordWrap(true);
    composer_differs_ = new QLabel(box);
    composer_differs_->setWordWrap(true);
    composer_differs_->setStyleSheet(QStringLiteral("color: #8a4b00;"));
    composer_differs_->hide();
    home_ = new QPushButton(box);
    start_ = new QPushButton(box);
    pause_ = new QPushButton(box);
    resume_ = new QPushButton(box);
    stop_ = new QPushButton(box);
    speed_ = new SpeedControl(box);
    for (QPushButton* button : {home_, start_, pause_, resume_, stop_}) {
        button->setMinimumHeight(44);
    }
    // Each has its key and takes the focus. While the device can move, Space and Esc never reach a button:
    // EmergencyStopKeys takes them first, so a focused Pause cannot swallow the emergency stop.
    bind_keys(*home_, KeyAction::kHome);
    bind_keys(*start_, KeyAction::kStart);
    bind_keys(*pause_, KeyAction::kPause);
    bind_keys(*resume_, KeyAction::kResume);
    bind_keys(*stop_, KeyAction::kStop);
    emergency_stop_ = new QPushButton(box);
    emergency_stop_->setObjectName(QStringLiteral("emergencyStop"));
    emergency_stop_->setFocusPolicy(Qt::NoFocus);
    // Its font is set here, not in the style sheet, so that size_emergency_stop() measures the font it has.
    QFont stop_font = emergency_stop_->font();
    stop_font.setPointSize(kEmergencyStopPointSize);
    stop_font.setBold(true);
    emergency_stop_->setFont(stop_font);
    emergency_stop_->setStyleSheet(
        QStringLiteral("#emergencyStop { background: #c62828; color: white;"
                       " border: 3px solid #7f0000; border-radius: 8px; }"
                       "#emergencyStop:pressed { background: #8e0000; }"));
    state_ = new QLabel(box);
    state_words_ = WordedLabel(state_, true);
    state_words_.show([] { return not_connected_text(); });
    state_->setStyleSheet(QStringLiteral("font-size: 14pt; font-weight: bold;"));
    exercise_ = new QLabel(box);
    repetition_ = new QLabel(box);
    time_left_ = new QLabel(box);
    exercise_words_ = WordedLabel(exercise_, true);
    repetition_words_ = WordedLabel(repetition_, true);
    time_left_words_ = WordedLabel(time_left_, true);
    for (QLabel* line : {state_, exercise_, repetition_, time_left_}) {
        line->setWordWrap(true);
        line->setMinimumWidth(kStatusMinWidthPx);  // wraps rather than widen the window
    }
    time_left_->setStyleSheet(QStringLiteral("font-size: 14pt;"));
    progress_ = new QProgressBar(box);
    progress_->setRange(0, 1000);
    progress_->setTextVisible(false);

    auto* device_row = new QHBoxLayout();
    device_row->addWidget(device_label_);
    device_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    device_->setMinimumContentsLength(12);  // a long serial path does not widen the window
    device_row->addWidget(device_, 1);
    device_row->addWidget(find_ports_);
    auto* buttons = new QHBoxLayout();
    for (QPushButton* button : {home_, start_, pause_, resume_, stop_}) {
        buttons->addWidget(button);
    }
    auto* left = new QVBoxLayout();
    left->addLayout(device_row);
    left->addWidget(patient_);
    auto* foot_row = new QHBoxLayout();
    foot_row->addWidget(foot_label_);
    foot_row->addWidget(foot_, 1);
    left->addLayout(foot_row);
    left->addWidget(plan_);
    left->addWidget(composer_differs_);
    left->addLayout(buttons);
    left->addWidget(speed_);
    auto* status = new QVBoxLayout();
    status->addWidget(state_);
    status->addWidget(exercise_);
    status->addWidget(repetition_);
    status->addWidget(time_left_);
    status->addWidget(progress_);
    auto* layout = new QHBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(left, 3);
    layout->addLayout(status, 2);
    layout->addWidget(emergency_stop_, 0, Qt::AlignTop);

    connect(find_ports_, &QPushButton::clicked, this, &RunScreen::refresh_ports);
    connect(foot_, &QComboBox::currentIndexChanged, this, [this] {
        show_foot();
        update_buttons();
    });
    connect(home_, &QPushButton::clicked, this, [this] {
        if (clinic_.run_blocked()) {
            return;
        }
        banner_->hide();
        const QString problem = runs_.home(device_setup());
        if (!problem.isEmpty()) {
            // The session words its refusal once; the screen's own sentence follows the language.
            banner_->show_fault(fixed_wording(problem),
                                [] { return tr("Nothing was recorded; no run was started."); });
        } else {
            state_words_.show([] { return tr("Homing…"); });
            live_timer_->start();  // the homing move's reports: where the platform goes
        }
        update_buttons();
    });
    connect(start_, &QPushButton::clicked, this, &RunScreen::start_run);
    connect(pause_, &QPushButton::clicked, &runs_, &clinic::RunService::pause);
    connect(resume_, &QPushButton::clicked, &runs_, &clinic::RunService::resume);
    connect(stop_, &QPushButton::clicked, &runs_, &clinic::RunService::stop);
    connect(speed_, &SpeedControl::speed_chosen, this, [this](int percent) {
        if (runs_.running()) {
            runs_.set_speed(percent);  // in range by the slider's own bounds; the run logs the change
        }
    });
    connect(emergency_stop_, &QPushButton::pressed, &runs_, &clinic::RunService::emergency_stop);
    return box;
}

QString RunScreen::device_choice() const {
    const QString text = device_->currentText().trimmed();
    return text.isEmpty() ? QStringLiteral("sim") : text;
}

clinic::DeviceSetup RunScreen::device_setup() const {
    return {device_choice(), clinic_.profile(), time_scale_};
}

void RunScreen::answer_checklist(const clinic::PreSessionChecklist& answers) {
    checklist_->set_answers(answers);
}

void RunScreen::refresh_ports() {
    const QString chosen = device_->currentText();
    device_->clear();
    device_->addItem(QStringLiteral("sim"));
    device_->setItemData(0, tr("The simulated platform"), Qt::ToolTipRole);
    for (const QSerialPortInfo& port : QSerialPortInfo::availablePorts()) {
        device_->addItem(QStringLiteral("serial:") + port.systemLocation());
        device_->setItemData(device_->count() - 1, port.description(), Qt::ToolTipRole);
    }
    const int index = device_->findText(chosen);
    device_->setCurrentIndex(index >= 0 ? index : 0);
}

void RunScreen::show_plan() {
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    patient_->set_full_text(
        patient ? tr("Patient: %1 %2")
                      .arg(QString::fromStdString(patient->code), QString::fromStdString(patient->name))
                : tr("Patient: none chosen (choose one on the Patients screen)"));
    const std::optional<sessions::SessionPlan>& plan = clinic_.run_plan();
    plan_->setText(plan ? tr("Plan: %1, %2 exercises, %3")
                              .arg(QString::fromStdString(plan->name))
                              .arg(plan->exercises.size())
                              .arg(clock_text(sessions::plan_duration_s(*plan)))
                        : tr("Plan: none (compose one and press \"Use this plan for the run\")"));
    show_composer_difference();
    update_buttons();
}

void RunScreen::watch_composer(const clinic::PlanDocument& document) {
    composer_ = &document;
    connect(&document, &clinic::PlanDocument::changed, this, [this] { show_composer_difference(); });
    show_composer_difference();
}

void RunScreen::show_composer_difference() {
    const std::optional<sessions::SessionPlan>& run_plan = clinic_.run_plan();
    const bool differs = composer_ && run_plan && composer_->plan().name == run_plan->name &&
                         !same_content(composer_->plan(), *run_plan);
    composer_differs_->setVisible(differs);
    if (differs) {
        composer_differs_->setText(
            tr("The composer's \"%1\" has changes this run does not include. To run them, press \"Use this "
               "plan for the run\" in the composer (%2).")
                .arg(QString::fromStdString(run_plan->name),
                     keys_text(key_binding(KeyAction::kUsePlanForRun))));
    }
}

std::optional<kinematics::FootSide> RunScreen::chosen_foot() const {
    const QVariant side = foot_->currentData();
    if (!side.isValid()) {
        return std::nullopt;
    }
    return static_cast<kinematics::FootSide>(side.toInt());
}

void RunScreen::preselect_foot() {
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    const int index =
        patient && patient->injured_side ? foot_->findData(static_cast<int>(*patient->injured_side)) : 0;
    foot_->setCurrentIndex(index);
    show_foot();
}

void RunScreen::show_foot() {
    const std::optional<kinematics::FootSide> foot = chosen_foot();
    // The live view draws the foot that will be moved; until one is confirmed, the patient's side.
    view_->set_foot(foot.value_or(clinic_.planning_side()));
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    if (!foot) {
        foot_->setToolTip(tr("Say which foot is strapped to the platform: the plan is mirrored for it."));
    } else if (patient && patient->injured_side && *patient->injured_side != *foot) {
        foot_->setToolTip(
            tr("Not the injured side recorded for this patient; the run's events will say so."));
    } else {
        foot_->setToolTip(tr("The plan is mirrored for this foot and checked again before anything moves."));
    }
}

void RunScreen::show_run_block() {
    if (clinic_.run_blocked()) {
        banner_->show_fault([this] { return clinic_.run_block(); },
                            [] { return tr("Home and Start are off; plans can still be composed."); });
        state_words_.show([] { return tr("Blocked"); });  // not "Ready": nothing can move
    } else if (showing_run_block_) {
        banner_->hide();
        state_words_.show([] { return not_connected_text(); });
    }
    showing_run_block_ = clinic_.run_blocked();
    update_buttons();
}

bool RunScreen::refuse_before_asking(bool needs_plan) {
    if (clinic_.run_blocked()) {
        return true;  // the button is off; a stray signal must not move the device either
    }
    banner_->hide();
    if (!clinic_.patient() || (needs_plan && !clinic_.run_plan())) {
        banner_->show_notice([needs_plan] {
            return needs_plan ? tr("Choose a patient and a plan first.") : tr("Choose a patient first.");
        });
        return true;
    }
    if (clinic_.store() == nullptr) {
        banner_->show_fault(
            [] { return tr("No database is open: the run could not be logged, so it does not start."); },
            [] { return tr("Nothing moved and nothing was recorded."); });
        update_buttons();
        return true;
    }
    if (!chosen_foot()) {
        banner_->show_notice([] { return tr("Confirm which foot is on the platform first."); });
        return true;
    }
    return false;
}

void RunScreen::start_jog(double speed_deg_s, bool home_when_needed) {
    if (refuse_before_asking(false)) {
        return;
    }
    clinic::JogRequest request;
    request.patient = *clinic_.patient();
    request.device = device_setup();
    request.side = *chosen_foot();
    request.speed_deg_s = speed_deg_s;
    request.home_when_needed = home_when_needed;
    if (const std::optional<clinic::RunRefusal> refused = runs_.start_jog(*clinic_.store(), request)) {
        show_refusal(*refused);
        return;
    }
    show_streaming_began();
}

void RunScreen::start_run() {
    if (refuse_before_asking(true)) {
        return;
    }
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    const std::optional<sessions::SessionPlan>& plan = clinic_.run_plan();
    const std::optional<kinematics::FootSide> foot = chosen_foot();
    const clinic::RunRequest request{*patient,         *plan, clinic_.run_plan_id(),
                                     device_setup(),   *foot, checklist_->checklist(true),
                                     speed_->percent()};
    std::vector<sessions::RunEvent> notes = clinic_.notes_for_next_run();
    if (patient->injured_side && *patient->injured_side != *foot) {
        const std::string side(kinematics::kFootSideNames.name(*foot));
        const std::string injured(kinematics::kFootSideNames.name(*patient->injured_side));
        notes.push_back(sessions::RunEvent{0.0,
                                           sessions::EventKind::kNote,
                                           "The foot on the platform (" + side +
                                               ") is not the patient's recorded injured side (" + injured +
                                               "); confirmed by the clinician.",
                                           std::string(sessions::event_code::kFootNotInjuredSide),
                                           {{"side", side}, {"injured_side", injured}}});
    }
    if (const std::optional<clinic::RunRefusal> refused = runs_.start(*clinic_.store(), request, notes)) {
        show_refusal(*refused);
        return;
    }
    clinic_.run_started();  // the notes are in this run's events now; the next run asks the checklist again
    pain_panel_->run_started();
    show_streaming_began();
}

void RunScreen::show_refusal(const clinic::RunRefusal& refused) {
    // The service words its refusal once; the screen's own sentences follow the language.
    if (refused.reason == clinic::RunRefusal::Reason::kPlanInvalid && !refused.report.violations.empty()) {
        const QString message = refused.message;
        const sessions::Violation first = refused.report.violations.front();
        banner_->show_fault(
            [message, first] { return tr("%1 The first: %2").arg(message, violation_sentence(first)); },
            [] { return tr("Nothing moved and nothing was recorded."); });
    } else {
        banner_->show_fault(fixed_wording(refused.message),
                            [] { return tr("Nothing moved and nothing was recorded."); });
    }
    // Not the state of an earlier run (an "EMERGENCY STOP" of minutes ago) but this answer.
    state_words_.show([] { return tr("Not started"); });
    showing_refusal_ = true;
    update_buttons();
}

void RunScreen::show_streaming_began() {
    showing_refusal_ = false;
    chart_->clear_traces();
    live_timer_->start();
    clinic_.notify_runs_changed();
    update_buttons();
}

void RunScreen::show_state(device::StreamerState state, const QString& why) {
    // The streamer's why is the device layer's English ("playing the plan", the plan time, a jog's pose):
    // the state's own words say it in the clinician's language, the live lines below say where the plan
    // is, and how a run ended the banner says when it ends. The why is kept in the run's device details.
    Q_UNUSED(why);
    state_words_.show([state] { return state_text(state); });
    update_buttons();
}

void RunScreen::show_ending(const clinic::RunEnding& ending) {
    live_timer_->stop();
    showing_log_backlog_ = false;  // the ending's banner says what was kept
    if (ending.jog) {
        jog_panel_->jog_ended();
    } else {
        pain_panel_->run_ended(ending);
    }
    show_live();
    show_measurement();  // the device no longer reports: its last pose is stale now
    const sessions::RunOutcome outcome = ending.outcome;
    state_words_.show([outcome] { return outcome_state_text(outcome); });
    // Worded from the ending's facts, so that a change of language says the same ending again.
    if (outcome == sessions::RunOutcome::kDeviceFault || outcome == sessions::RunOutcome::kEmergencyStop) {
        banner_->show_fault([ending] { return ending_what_happened(ending); },
                            [ending] { return ending_what_was_kept(ending); });
    } else {
        banner_->show_notice([ending] {
            return ending_what_happened(ending) + QLatin1Char(' ') + ending_what_was_kept(ending);
        });
    }
    if (outcome == sessions::RunOutcome::kCompleted) {
        progress_->setValue(progress_->maximum());
        time_left_words_.show([] { return tr("Time left: 0:00"); });
        repetition_words_.show([] { return QString(); });  // no repetition plays, nor waits, now
    } else {
        // The exercise and the time left were the run's while it played; nothing is left of them now.
        exercise_words_.show(
            [] { return tr("The run ended before the plan's end; the bar shows how far it got."); });
        repetition_words_.show([] { return QString(); });
        time_left_words_.show([] { return QString(); });
    }
    clinic_.notify_runs_changed();
    update_buttons();
}

QString RunScreen::not_connected_text() {
    return tr("Not connected: Home or Start connects to the device first.");
}

QString RunScreen::outcome_state_text(sessions::RunOutcome outcome) {
    switch (outcome) {
        case sessions::RunOutcome::kCompleted:
            return tr("Completed");
        case sessions::RunOutcome::kStopped:
            return tr("Stopped");
        case sessions::RunOutcome::kEmergencyStop:
            return tr("EMERGENCY STOP");
        case sessions::RunOutcome::kDeviceFault:
            return tr("DEVICE FAULT");
    }
    return {};
}

void RunScreen::show_measurement() {
    const clinic::MeasuredPose pose = runs_.measured_pose();
    switch (pose.freshness) {
        case clinic::Freshness::kFresh:
            view_->set_measured(degrees_of(*pose.angles_rad));
            return;
        case clinic::Freshness::kStale:
            view_->set_measured_stale(degrees_of(*pose.angles_rad));
            return;
        case clinic::Freshness::kUnknown:
            view_->set_measured_unknown();
            return;
    }
}

void RunScreen::show_latch() {
    if (const std::optional<clinic::StopLatch>& latch = runs_.latch()) {
        acknowledge_->show_latch(*latch);
        view_->set_device_halted(latch->halt_unconfirmed ? tr("The device did not confirm that it stopped: "
                                                              "use the platform's hardware emergency stop.")
                                 : latch->cause == clinic::StopLatch::Cause::kDeviceFault
                                     ? tr("Device halted: a device fault, not yet acknowledged.")
                                     : tr("Device halted: an emergency stop, not yet acknowledged."));
    } else {
        acknowledge_->hide();
        view_->set_device_halted({});
    }
    update_buttons();
}

void RunScreen::show_profile_change() {
    const QString name = QString::fromStdString(clinic_.profile().name);
    if (showing_refusal_) {
        banner_->hide();  // a refusal under the old profile says nothing of the new one
        showing_refusal_ = false;
    }
    const clinic::PoseVerdict neutral = clinic::judge_neutral(clinic_.mechanism(), clinic_.pose_limits());
    if (!neutral.allowed()) {
        const bool reachable = neutral.reachable();
        const bool singular = neutral.condition_number.has_value();
        banner_->show_fault(
            [name, reachable, singular] {
                const QString why = !reachable ? tr("out of the platform's reach")
                                    : singular
                                        ? tr("too close to a position where the platform loses control "
                                             "of a movement")
                                        : tr("outside the clinical range");
                return tr("No plan can run with the device profile %1: every plan starts and ends at "
                          "neutral, "
                          "and neutral is %2.")
                    .arg(name, why);
            },
            [] { return tr("Choose another device profile in Settings; plans can still be composed."); });
    }
    if (!runs_.device_active() && !runs_.awaiting_acknowledge() && !clinic_.run_blocked()) {
        // A home made with the old profile is not kept (another device setup): "Ready to start" is not true.
        state_words_.show([name] {
            return tr("Device profile %1 in use: Start homes the device with it first.").arg(name);
        });
    }
    update_buttons();
}

void RunScreen::show_homing() {
    const std::optional<std::array<clinic::HomingWatch::Leg, 3>> legs = runs_.homing_legs();
    if (!legs) {
        return;  // no report yet
    }
    exercise_words_.show([legs = *legs] {
        QStringList words;
        for (std::size_t i = 0; i < legs.size(); ++i) {
            const int actuator = static_cast<int>(i) + 1;
            words << (legs[i].home() ? tr("actuator %1 home").arg(actuator)
                                     : tr("actuator %1 %2 % (%3 mm to go)")
                                           .arg(actuator)
                                           .arg(legs[i].done_fraction * 100.0, 0, 'f', 0)
                                           .arg(legs[i].to_go_m * 1000.0, 0, 'f', 1));
        }
        return tr("Homing: %1").arg(words.join(QStringLiteral(", ")));
    });
    repetition_words_.clear();
    time_left_words_.clear();
    double least_done = 1.0;
    for (const clinic::HomingWatch::Leg& leg : *legs) {
        least_done = std::min(least_done, leg.done_fraction);
    }
    progress_->setValue(static_cast<int>(std::lround(least_done * progress_->maximum())));
}

void RunScreen::show_log_backlog() {
    const std::optional<clinic::LogBacklog> backlog = runs_.log_backlog();
    if (!backlog || !backlog->worth_showing()) {
        if (showing_log_backlog_) {
            banner_->hide();  // the database took what waited
            showing_log_backlog_ = false;
        }
        return;
    }
    showing_log_backlog_ = true;
    const std::int64_t rows = backlog->rows_waiting;
    const bool refused = backlog->problem.has_value();
    banner_->show_fault(
        [rows, refused] {
            return refused ? tr("The database does not take this run's log now: %1 rows wait. The run stops "
                                "safely.")
                                 .arg(rows)
                           : tr("The run's log is behind: %1 rows wait for the database.").arg(rows);
        },
        [] {
            return tr(
                "Nothing is lost: the rows wait in memory, copied to a recovery file on this computer as "
                "they wait, and arrive if the database takes them again; what it still refuses when the run "
                "is closed stays in that file, which Settings offers to import.");
        });
}

void RunScreen::show_live() {
    show_measurement();
    show_log_backlog();
    if (runs_.homing()) {
        show_homing();
        return;
    }
    const std::optional<device::StreamProgress> progress = runs_.progress();
    if (!progress || !progress->commanded) {
        return;  // nothing sent yet (connecting, homing)
    }
    // The streamer's own record of what it sent and what it measured: during the lead-in and the glide
    // back to neutral the commanded pose is not on the plan.
    const sessions::TrajectorySample& commanded = *progress->commanded;
    view_->set_commanded(degrees_of(commanded.angles_rad));
    chart_->append_live(progress->run_time_s, commanded.lengths_m, progress->measured_m);
    if (runs_.latest_run()->jog) {
        show_jog_live(*progress);
        return;
    }

    const sessions::SessionPlan& plan = runs_.latest_run()->plan;
    const int exercise = commanded.exercise_index;
    exercise_words_.show([this, exercise] { return exercise_text(exercise); });
    const int repetitions = exercise >= 0 && exercise < static_cast<int>(plan.exercises.size())
                                ? plan.exercises[static_cast<std::size_t>(exercise)].repetitions
                                : 0;
    const int repetition = commanded.repetition;
    repetition_words_.show([repetition, repetitions] {
        return repetition >= 0 ? tr("Repetition %1 of %2").arg(repetition + 1).arg(repetitions)
                               : tr("Between repetitions");
    });
    speed_->show_speed(static_cast<int>(std::lround(progress->speed_fraction * 100.0)));
    // At the speed in force: a quarter-speed run takes four times the plan's time still to play.
    const QString left = clock_text((progress->plan_duration_s - progress->plan_time_s) /
                                    std::max(progress->speed_fraction, device::kMinSpeedFraction));
    time_left_words_.show([left] { return tr("Time left: %1").arg(left); });
    progress_->setValue(static_cast<int>(std::lround(progress->fraction() * progress_->maximum())));
}

void RunScreen::show_jog_live(const device::StreamProgress& progress) {
    // A jog has no exercises, repetitions or end: what it moves, and how fast, instead.
    const double speed_deg_s = runs_.jog_request() ? runs_.jog_request()->speed_deg_s : 0.0;
    exercise_words_.show([speed_deg_s] {
        return tr("Jog at %1°/s: hold a direction to move the foot, let go to hold.")
            .arg(speed_deg_s, 0, 'f', 0);
    });
    const bool moving = progress.jog_move.has_value() && !progress.jog_held_because;
    repetition_words_.show([moving] { return moving ? tr("Moving") : tr("Holding"); });
    time_left_words_.show([] { return QString(); });
    progress_->setValue(0);
}

QString RunScreen::exercise_text(int exercise) const {
    if (!runs_.latest_run()) {
        return {};
    }
    const sessions::SessionPlan& plan = runs_.latest_run()->plan;
    const QString name = exercise >= 0 && exercise < static_cast<int>(plan.exercises.size())
                             ? exercise_summary(plan.exercises[static_cast<std::size_t>(exercise)])
                             : QString();
    return tr("Exercise %1 of %2: %3").arg(exercise + 1).arg(plan.exercises.size()).arg(name);
}

void RunScreen::update_buttons() {
    using device::StreamerState;
    const bool running = runs_.running();
    const StreamerState state = runs_.state();
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    const std::optional<int> pain_stop_rule =
        patient && clinic_.store() != nullptr ? clinic_.store()->pain_stop_rule(patient->id) : std::nullopt;
    if (runs_.running()) {
        checklist_->show_run_in_progress();
    } else {
        checklist_->show_reason(chosen_foot().has_value(), pain_stop_rule);
    }
    const bool checklist_complete =
        clinic::checklist_refusal(checklist_->checklist(chosen_foot().has_value()), pain_stop_rule).isEmpty();
    const bool ready = patient.has_value() && clinic_.run_plan().has_value() && chosen_foot().has_value() &&
                       checklist_complete;
    // After an emergency stop or a fault nothing is offered until the patient has been checked.
    const bool may_move = !runs_.device_active() && !clinic_.run_blocked() && !runs_.awaiting_acknowledge();
    device_->setEnabled(!runs_.device_active());
    foot_->setEnabled(!runs_.device_active());
    home_->setEnabled(may_move);
    start_->setEnabled(may_move && ready);
    pause_->setEnabled(running && (state == StreamerState::kPlaying || state == StreamerState::kResuming));
    resume_->setEnabled(running && (state == StreamerState::kPaused || state == StreamerState::kPausing));
    stop_->setEnabled(running && state != StreamerState::kStopping);
    checklist_->setEnabled(!runs_.device_active());
    pain_panel_->update_buttons();
    jog_panel_->update_buttons();
}

}  // namespace talus::ui
