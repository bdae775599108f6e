#include "replay/replay_screen.hpp"

#include <exception>

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFileDialog>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

#include "charts/leg_length_chart.hpp"
#include "charts/outcome_progress_chart.hpp"
#include "charts/range_progress_chart.hpp"
#include "common/clinical_labels.hpp"
#include "common/dialog_guard.hpp"
#include "common/event_wording.hpp"
#include "common/exercise_wording.hpp"
#include "common/key_bindings.hpp"
#include "common/run_table.hpp"
#include "common/run_wording.hpp"
#include "common/split_on_first_show.hpp"
#include "replay/run_pain_wording.hpp"
#include "replay/run_report.hpp"
#include "replay/run_summary_model.hpp"
#include "talus/clinic/clinic.hpp"
#include "talus/kinematics/pose.hpp"
#include "talus/sessions/run_summary.hpp"
#include "view3d/platform_view.hpp"
#include "view3d/playback_bar.hpp"
#include "view3d/pose_playback.hpp"
#include "view3d/timed_pose.hpp"

namespace talus::ui {

namespace {
QString text_of(const std::exception& error) {
    return QString::fromStdString(error.what());
}
}  // namespace

ReplayScreen::ReplayScreen(clinic::Clinic& clinic, QWidget* parent) : QWidget(parent), clinic_(clinic) {
    playback_ = new PosePlayback(this);
    view_ = new PlatformView(this);
    view_->set_mechanism(clinic_.mechanism());
    playback_bar_ = new PlaybackBar(playback_, this);
    chart_ = new LegLengthChart(this);
    progress_chart_ = new RangeProgressChart(this);
    movement_ = new QComboBox(this);
    for (const kinematics::Axis axis : {kinematics::kTheta, kinematics::kPhi, kinematics::kPsi}) {
        movement_->addItem(QString(), static_cast<int>(axis));  // named in retranslate()
    }
    title_ = new QLabel(this);
    title_words_ = WordedLabel(title_);
    title_words_.show([] { return tr("No run chosen"); });
    title_->setStyleSheet(QStringLiteral("font-size: 14pt; font-weight: bold;"));
    title_->setWordWrap(true);  // a long plan name must not widen the screen
    status_ = new QLabel(this);
    status_words_ = WordedLabel(status_);
    status_->setWordWrap(true);

    auto* view_column = new QWidget(this);
    auto* view_layout = new QVBoxLayout(view_column);
    view_layout->setContentsMargins(0, 0, 0, 0);
    view_layout->addWidget(title_);
    view_layout->addWidget(view_, 1);
    view_layout->addWidget(playback_bar_);

    // The runs wide enough for their started, patient, plan and outcome; the 3D view the rest.
    auto* top = new QSplitter(Qt::Horizontal, this);
    top->addWidget(build_run_column());
    top->addWidget(view_column);
    split_on_first_show(*top, {2, 3});
    auto* bottom = new QSplitter(Qt::Horizontal, this);
    bottom->addWidget(chart_);
    bottom->addWidget(build_progress_tabs());
    split_on_first_show(*bottom, {1, 1});
    auto* body = new QSplitter(Qt::Vertical, this);
    body->addWidget(top);
    body->addWidget(bottom);
    // In proportion at any window size: with stretch factors only, the plots below keep their small size
    // hint and a tall window's extra height all goes to the panes above.
    split_on_first_show(*body, {3, 2});
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(status_);
    layout->addWidget(body, 1);

    connect(playback_, &PosePlayback::pose_changed, view_, &PlatformView::set_commanded);
    connect(playback_, &PosePlayback::measured_changed, view_, &PlatformView::set_measured);
    connect(movement_, &QComboBox::currentIndexChanged, this,
            [this] { progress_chart_->set_axis(movement_->currentData().toInt()); });
    connect(&clinic_, &clinic::Clinic::patient_changed, this, [this] {
        reload_runs();
        reload_progress();
    });
    connect(&clinic_, &clinic::Clinic::runs_changed, this, [this] {
        reload_runs();
        reload_progress();
    });
    connect(&clinic_, &clinic::Clinic::assessments_changed, this, &ReplayScreen::reload_progress);
    connect(&clinic_, &clinic::Clinic::patients_changed, this, &ReplayScreen::reload_progress);
    connect(&clinic_, &clinic::Clinic::replay_requested, this, [this](std::int64_t run_id) {
        const QString problem = load_run(run_id);
        if (!problem.isEmpty()) {
            report(fixed_wording(problem), true);
        }
    });
    connect(&clinic_, &clinic::Clinic::profile_changed, this,
            &ReplayScreen::show_profile_until_a_run_is_chosen);
    show_profile_until_a_run_is_chosen();
    progress_chart_->set_axis(movement_->currentData().toInt());
    reload_runs();
    reload_progress();
    retranslate();
}

void ReplayScreen::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void ReplayScreen::retranslate() {
    for (int i = 0; i < movement_->count(); ++i) {
        movement_->setItemText(i,
                               movement_name(static_cast<kinematics::Axis>(movement_->itemData(i).toInt())));
    }
    runs_group_->setTitle(tr("Runs"));
    runs_->runs()->retranslate();
    events_label_->setText(tr("Events"));
    device_details_->setText(tr("Device &details"));
    device_details_->setToolTip(
        tr("Also list what the device layer noted for engineers: the connection, "
           "timing, the device's clock and states."));
    progress_tabs_->setTabText(0, tr("Range over time"));
    progress_tabs_->setTabText(1, tr("Pain and CAIT"));
    progress_tabs_->setTabText(2, tr("This session"));
    summary_model_->retranslate();
    summary_notes_words_.reword();
    export_csv_->setText(tr("&Export run to CSV…"));
    export_pdf_->setText(tr("Session &report (PDF)…"));
    show_events();
    title_words_.reword();
    status_words_.reword();
}

QWidget* ReplayScreen::build_run_column() {
    runs_group_ = new QGroupBox(this);
    auto* group = runs_group_;
    // The samples column is the patients screen's; here the run's own summary line says it.
    runs_ = new RunTable({RunTableModel::kSamples}, group);
    events_ = new QListWidget(group);
    events_->setMaximumHeight(120);
    device_details_ = new QCheckBox(group);
    export_csv_ = new QPushButton(group);
    export_pdf_ = new QPushButton(group);
    export_csv_->setEnabled(false);
    export_pdf_->setEnabled(false);
    bind_keys(*export_csv_, KeyAction::kExportCsv);
    bind_keys(*export_pdf_, KeyAction::kSessionReport);
    auto* buttons = new QHBoxLayout();
    buttons->addWidget(export_csv_);
    buttons->addWidget(export_pdf_);
    auto* layout = new QVBoxLayout(group);
    layout->addWidget(runs_, 1);
    events_label_ = new QLabel(group);
    auto* events_row = new QHBoxLayout();
    events_row->addWidget(events_label_);
    events_row->addStretch(1);
    events_row->addWidget(device_details_);
    layout->addLayout(events_row);
    layout->addWidget(events_);
    connect(device_details_, &QCheckBox::toggled, this, [this] { show_events(); });
    layout->addLayout(buttons);

    connect(runs_, &RunTable::run_chosen, this, [this](std::int64_t run_id) {
        const QString problem = load_run(run_id);
        if (!problem.isEmpty()) {
            report(fixed_wording(problem), true);
        }
    });
    connect(export_csv_, &QPushButton::clicked, this, [this] {
        if (!dialog_may_open()) {
            report(no_dialog_now_text, true);
            return;
        }
        const QString path = QFileDialog::getSaveFileName(
            this, tr("Export run"), QStringLiteral("run-%1.csv").arg(replay_->run().id), tr("CSV (*.csv)"));
        if (!path.isEmpty()) {
            const QString problem = export_csv(path);
            report(problem.isEmpty() ? Wording([path] { return tr("Exported to %1.").arg(path); })
                                     : fixed_wording(problem),
                   !problem.isEmpty());
        }
    });
    connect(export_pdf_, &QPushButton::clicked, this, [this] {
        if (!dialog_may_open()) {
            report(no_dialog_now_text, true);
            return;
        }
        const QString path = QFileDialog::getSaveFileName(this, tr("Session report"),
                                                          QStringLiteral("run-%1.pdf").arg(replay_->run().id),
                                                          tr("PDF (*.pdf)"));
        if (!path.isEmpty()) {
            const QString problem = export_pdf(path);
            report(problem.isEmpty() ? Wording([path] { return tr("Report written to %1.").arg(path); })
                                     : fixed_wording(problem),
                   !problem.isEmpty());
        }
    });
    return group;
}

QWidget* ReplayScreen::build_progress_tabs() {
    progress_tabs_ = new QTabWidget(this);
    auto* range_tab = new QWidget(progress_tabs_);
    auto* range_layout = new QVBoxLayout(range_tab);
    range_layout->setContentsMargins(0, 0, 0, 0);
    range_layout->addWidget(movement_);
    range_layout->addWidget(progress_chart_, 1);
    progress_tabs_->addTab(range_tab, QString());
    outcome_chart_ = new OutcomeProgressChart(progress_tabs_);
    outcome_chart_->setMinimumHeight(0);  // the tab's height is the range chart's; this one fits in it
    progress_tabs_->addTab(outcome_chart_, QString());

    auto* session_tab = new QWidget(progress_tabs_);
    summary_model_ = new RunSummaryModel(session_tab);
    summary_table_ = new QTableView(session_tab);
    summary_table_->setObjectName(QStringLiteral("run_summary_table"));
    summary_table_->setModel(summary_model_);
    summary_table_->verticalHeader()->hide();
    summary_table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    summary_table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    summary_notes_ = new QLabel(session_tab);
    summary_notes_->setObjectName(QStringLiteral("run_summary_notes"));
    summary_notes_->setWordWrap(true);
    summary_notes_->setTextFormat(Qt::PlainText);
    summary_notes_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    summary_notes_words_ = WordedLabel(summary_notes_);
    // Scrolled rather than grown: many presses of the Pain button must not squeeze the 3D view above.
    auto* notes_area = new QScrollArea(session_tab);
    notes_area->setWidget(summary_notes_);
    notes_area->setWidgetResizable(true);
    notes_area->setFrameShape(QFrame::NoFrame);
    auto* session_layout = new QVBoxLayout(session_tab);
    session_layout->setContentsMargins(0, 0, 0, 0);
    session_layout->addWidget(summary_table_, 3);
    session_layout->addWidget(notes_area, 2);
    progress_tabs_->addTab(session_tab, QString());
    return progress_tabs_;
}

void ReplayScreen::show_summary() {
    if (!replay_) {
        summary_model_->set_summary(std::nullopt);
        summary_notes_words_.show(
            [] { return tr("Choose a run to see what it planned, reached and hurt."); });
        return;
    }
    std::optional<sessions::PatientProgress> progress;
    const std::int64_t patient_id = replay_->run().patient_id;
    if (progress_ && progress_->patient.id == patient_id) {
        progress = progress_;
    } else if (clinic_.store() != nullptr) {
        try {
            progress = sessions::patient_progress(*clinic_.store(), patient_id);
        } catch (const std::exception& error) {
            summary_model_->set_summary(std::nullopt);
            summary_notes_words_.show([why = text_of(error)] {
                return tr("The run's patient's records cannot be read: %1").arg(why);
            });
            return;
        }
    }
    const sessions::RunSummary summary =
        sessions::summarize_run(replay_->plan(), replay_->run().id, replay_->run().started_at,
                                progress.value_or(sessions::PatientProgress{}));
    summary_model_->set_summary(summary);
    summary_notes_words_.show([summary] {
        return (QStringList{assessment_in_force_text(summary)} + run_pain_lines(summary))
            .join(QLatin1Char('\n'));
    });
}

void ReplayScreen::show_profile_until_a_run_is_chosen() {
    if (!replay_) {  // a chosen run shows the profile frozen with it
        view_->set_mechanism(clinic_.mechanism());
        chart_->set_stroke_limits(clinic_.profile().stroke_min_m, clinic_.profile().stroke_max_m);
    }
}

void ReplayScreen::report(Wording message, bool problem) {
    status_->setStyleSheet(problem ? QStringLiteral("color: #b00020;") : QString());
    status_words_.show(std::move(message));
}

void ReplayScreen::reload_runs() {
    if (clinic_.store() == nullptr) {
        runs_->set_runs({});
        return;
    }
    std::vector<sessions::RunRecord> runs;
    try {
        const std::optional<sessions::Patient>& patient = clinic_.patient();
        runs = clinic_.store()->runs(patient ? std::optional<std::int64_t>(patient->id) : std::nullopt);
    } catch (const std::exception& error) {
        report([why = text_of(error)] { return tr("The runs cannot be read: %1").arg(why); }, true);
        return;
    }
    runs_->set_runs(std::move(runs), clinic_.run_in_progress());
    if (replay_) {
        runs_->show_run(replay_->run().id);
    }
}

void ReplayScreen::reload_progress() {
    progress_.reset();
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    if (patient && clinic_.store() != nullptr) {
        try {
            progress_ = sessions::patient_progress(*clinic_.store(), patient->id);
        } catch (const std::exception& error) {
            report(
                [why = text_of(error)] { return tr("The patient's progress cannot be read: %1").arg(why); },
                true);
        }
    }
    progress_chart_->set_progress(progress_.value_or(sessions::PatientProgress{}));
    outcome_chart_->set_progress(progress_.value_or(sessions::PatientProgress{}));
    show_summary();
}

QString ReplayScreen::load_run(std::int64_t run_id) {
    if (clinic_.store() == nullptr) {
        return tr("No database is open.");
    }
    std::unique_ptr<sessions::RunReplay> loaded;
    std::vector<TimedPose> poses;
    try {
        loaded = std::make_unique<sessions::RunReplay>(sessions::RunReplay::load(*clinic_.store(), run_id));
        poses = timed_poses(*loaded);
        playback_->set_samples(poses);
    } catch (const std::exception& error) {
        return tr("Run %1 cannot be replayed: %2").arg(run_id).arg(text_of(error));
    }
    replay_ = std::move(loaded);
    runs_->show_run(run_id);  // chosen elsewhere (a double-click on the patients screen): marked here too
    // The run is shown on the device it ran on, whatever profile is in use today.
    view_->set_mechanism(kinematics::make_mechanism(replay_->profile()));
    // The samples are the platform's angles, mirrored for the run's foot; runs logged before the foot was
    // recorded were played as planned, which the right foot's drawing comes closest to.
    view_->set_foot(replay_->run().side.value_or(kinematics::FootSide::kRight));
    playback_->seek(0.0);

    std::vector<double> commanded_time, measured_time;
    std::vector<kinematics::LegLengths> commanded, measured;
    for (const sessions::ReplaySample& sample : replay_->samples()) {
        commanded_time.push_back(sample.commanded.t_s);
        commanded.push_back(sample.commanded.lengths_m);
        if (sample.measured_lengths_m) {
            measured_time.push_back(sample.commanded.t_s);
            measured.push_back(*sample.measured_lengths_m);
        }
    }
    chart_->set_stroke_limits(replay_->profile().stroke_min_m, replay_->profile().stroke_max_m);
    chart_->set_commanded(commanded_time, commanded);
    chart_->set_measured(measured_time, measured);

    events_->clear();  // a new run: no event of the old one stays chosen
    show_events();
    show_summary();
    const sessions::RunRecord run = replay_->run();
    title_words_.show([run] {
        const QString title = tr("Run %1: %2, %3, %4")
                                  .arg(run.id)
                                  .arg(QString::fromStdString(run.plan_name),
                                       iso_to_local_text(run.started_at), outcome_label(run.outcome));
        return run.user_name ? tr("%1, run by %2").arg(title, QString::fromStdString(*run.user_name)) : title;
    });
    report(
        [samples = replay_->samples().size(), measured = measured.size(),
         duration = clock_text(replay_->duration_s())] {
            return tr("%1 samples, %2 measured, %3 long.").arg(samples).arg(measured).arg(duration);
        },
        false);
    export_csv_->setEnabled(true);
    export_pdf_->setEnabled(true);
    return {};
}

void ReplayScreen::show_events() {
    const int current = events_->currentRow();
    events_->clear();
    if (!replay_) {
        return;
    }
    // Runs logged before the foot was recorded were played as planned, as for the right foot.
    const kinematics::FootSide side = replay_->run().side.value_or(kinematics::FootSide::kRight);
    for (const sessions::StoredEvent& stored : replay_->events()) {
        if (stored.event.kind == sessions::EventKind::kDevice && !device_details_->isChecked()) {
            continue;
        }
        const QString words = event_words(stored.event, side);
        events_->addItem(QStringLiteral("%1  %2  %3")
                             .arg(clock_text(stored.event.t_s), event_label(stored.event.kind), words));
        events_->item(events_->count() - 1)->setToolTip(words);  // a long line is cut at the list's edge
    }
    events_->setCurrentRow(current);
}

QString ReplayScreen::export_csv(const QString& path) const {
    if (!replay_) {
        return tr("Choose a run first.");
    }
    try {
        sessions::export_replay_csv(*replay_, path.toStdString());
    } catch (const std::exception& error) {
        return tr("The run was not exported: %1").arg(text_of(error));
    }
    return {};
}

QString ReplayScreen::export_pdf(const QString& path) const {
    if (!replay_) {
        return tr("Choose a run first.");
    }
    std::optional<sessions::PatientProgress> progress;
    std::optional<clinic::AuditAnchor> audit_end;
    if (clinic_.store() != nullptr) {
        try {
            progress = sessions::patient_progress(*clinic_.store(), replay_->run().patient_id);
        } catch (const std::exception&) {
            // The report is still worth having without the progress section; it says so by leaving it out.
        }
        try {
            if (const auto last = clinic_.store()->last_audit_entry()) {
                audit_end = clinic::audit_anchor_of(*last, clinic::kShortestAnchorHash);
            }
        } catch (const std::exception&) {
            // Without it the report lacks only its integrity line.
        }
    }
    return write_run_report_pdf(path, *replay_, progress, audit_end);
}

}  // namespace talus::ui
