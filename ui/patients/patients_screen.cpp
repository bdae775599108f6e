#include "patients/patients_screen.hpp"

#include <exception>

#include <QDateTime>
#include <QEvent>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QShortcut>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

#include "charts/outcome_progress_chart.hpp"
#include "common/key_bindings.hpp"
#include "common/run_table.hpp"
#include "common/run_wording.hpp"
#include "common/split_on_first_show.hpp"
#include "patients/cait_form.hpp"
#include "patients/pain_rule_editor.hpp"
#include "patients/patient_form.hpp"
#include "patients/patient_table_model.hpp"
#include "patients/rom_assessment_editor.hpp"
#include "talus/clinic/clinic.hpp"
#include "talus/sessions/patient_progress.hpp"

namespace talus::ui {

PatientsScreen::PatientsScreen(clinic::Clinic& clinic, QWidget* parent) : QWidget(parent), clinic_(clinic) {
    model_ = new PatientTableModel(this);
    filter_ = new QSortFilterProxyModel(this);
    filter_->setSourceModel(model_);
    filter_->setFilterKeyColumn(-1);  // code, name and sport alike
    filter_->setFilterCaseSensitivity(Qt::CaseInsensitive);
    filter_->setSortCaseSensitivity(Qt::CaseInsensitive);

    search_ = new QLineEdit(this);
    search_->setClearButtonEnabled(true);
    list_ = new QTableView(this);
    list_->setModel(filter_);
    list_->setSelectionBehavior(QAbstractItemView::SelectRows);
    list_->setSelectionMode(QAbstractItemView::SingleSelection);
    list_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    list_->setSortingEnabled(true);
    list_->sortByColumn(PatientTableModel::kCode, Qt::AscendingOrder);
    list_->verticalHeader()->hide();
    list_->horizontalHeader()->setStretchLastSection(true);
    list_->setTabKeyNavigation(false);  // arrows move in the list; Tab goes on to the next control
    new_patient_ = new QPushButton(this);
    bind_keys(*new_patient_, KeyAction::kNewPatient);
    auto* find = new QShortcut(key_binding(KeyAction::kFindPatient).keys, search_);
    connect(find, &QShortcut::activated, this, [this] {
        search_->setFocus(Qt::ShortcutFocusReason);
        search_->selectAll();
    });

    auto* left = new QWidget(this);
    auto* left_layout = new QVBoxLayout(left);
    left_layout->addWidget(search_);
    left_layout->addWidget(list_, 1);
    left_layout->addWidget(new_patient_);

    heading_ = new QLabel(this);
    heading_->setStyleSheet(QStringLiteral("font-size: 15pt; font-weight: bold;"));
    heading_words_ = WordedLabel(heading_);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("patients_status"));
    status_words_ = WordedLabel(status_);
    status_->setWordWrap(true);
    form_ = new PatientForm(this);
    assessments_ = new RomAssessmentEditor(this);
    runs_ = new RunTable({RunTableModel::kPatient}, this);  // all of them are this patient's

    auto* details = new QWidget(this);
    auto* details_layout = new QVBoxLayout(details);
    form_group_ = new QGroupBox(details);
    (new QVBoxLayout(form_group_))->addWidget(form_);
    rom_group_ = new QGroupBox(details);
    (new QVBoxLayout(rom_group_))->addWidget(assessments_);
    runs_group_ = new QGroupBox(details);
    (new QVBoxLayout(runs_group_))->addWidget(runs_);
    details_layout->addWidget(heading_);
    details_layout->addWidget(status_);
    auto* columns = new QHBoxLayout();
    columns->addWidget(form_group_, 1);
    columns->addWidget(rom_group_, 1);
    details_layout->addLayout(columns);
    details_layout->addWidget(runs_group_, 1);
    cait_ = new CaitForm(details);
    pain_rule_ = new PainRuleEditor(details);
    outcomes_chart_ = new OutcomeProgressChart(details);
    cait_group_ = new QGroupBox(details);
    (new QVBoxLayout(cait_group_))->addWidget(cait_);
    outcomes_group_ = new QGroupBox(details);
    auto* outcomes_layout = new QVBoxLayout(outcomes_group_);
    outcomes_layout->addWidget(pain_rule_);
    outcomes_layout->addWidget(outcomes_chart_, 1);
    auto* outcome_columns = new QHBoxLayout();
    outcome_columns->addWidget(cait_group_, 1);
    outcome_columns->addWidget(outcomes_group_, 1);
    details_layout->addLayout(outcome_columns);
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(details);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);

    auto* splitter = new QSplitter(this);
    splitter->addWidget(left);
    splitter->addWidget(scroll);
    split_on_first_show(*splitter, {360, 900});  // the list wide enough for code, name and year of birth
    (new QVBoxLayout(this))->addWidget(splitter);

    connect(search_, &QLineEdit::textChanged, filter_, &QSortFilterProxyModel::setFilterFixedString);
    connect(list_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                if (!current.isValid()) {
                    return;
                }
                const std::int64_t id = current.data(PatientTableModel::kPatientIdRole).toLongLong();
                composing_new_ = false;
                if (clinic_.patient() && clinic_.patient()->id == id) {
                    show_current_patient();  // back from a new patient's form: the clinic did not change
                } else {
                    clinic_.select_patient(id);
                }
            });
    connect(new_patient_, &QPushButton::clicked, this, &PatientsScreen::start_new_patient);
    connect(form_, &PatientForm::save_requested, this, &PatientsScreen::save_patient);
    connect(assessments_, &RomAssessmentEditor::record_requested, this, &PatientsScreen::record_assessment);
    connect(runs_, &RunTable::run_activated, &clinic_, &clinic::Clinic::request_replay);
    connect(cait_, &CaitForm::record_requested, this, &PatientsScreen::record_cait);
    connect(pain_rule_, &PainRuleEditor::set_requested, this, &PatientsScreen::set_pain_rule);
    connect(&clinic_, &clinic::Clinic::patients_changed, this, &PatientsScreen::reload_patients);
    connect(&clinic_, &clinic::Clinic::patient_changed, this, &PatientsScreen::show_current_patient);
    connect(&clinic_, &clinic::Clinic::runs_changed, this, &PatientsScreen::reload_runs);
    connect(&clinic_, &clinic::Clinic::assessments_changed, this, &PatientsScreen::show_current_patient);
    reload_patients();
    show_current_patient();
    retranslate();
}

void PatientsScreen::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void PatientsScreen::retranslate() {
    search_->setPlaceholderText(tr("Search by code, name or sport"));
    new_patient_->setText(tr("&New patient"));
    model_->retranslate();
    runs_->runs()->retranslate();
    runs_->setToolTip(tr("Double-click a run to replay it"));
    form_group_->setTitle(tr("Patient"));
    rom_group_->setTitle(tr("Range-of-motion assessment"));
    runs_group_->setTitle(tr("Runs"));
    cait_group_->setTitle(tr("Cumberland Ankle Instability Tool (CAIT)"));
    outcomes_group_->setTitle(tr("Pain and outcomes"));
    heading_words_.reword();
    status_words_.reword();
}

void PatientsScreen::select_row(int row) {
    list_->setCurrentIndex(filter_->index(row, 0));
}

void PatientsScreen::start_new_patient() {
    composing_new_ = true;
    {
        // No row highlighted while the form is nobody's, whatever an add that fails leaves.
        const QSignalBlocker blocker(list_->selectionModel());
        list_->selectionModel()->clear();
    }
    show_patient(std::nullopt);
    if (const std::optional<sessions::Patient>& kept = clinic_.patient()) {
        report(
            [code = QString::fromStdString(kept->code)] {
                return tr("New patient: %1 stays the patient of the Run screen until the new one is added.")
                    .arg(code);
            },
            false);
    }
    form_->code_edit()->setFocus();
}

void PatientsScreen::report(Wording message, bool problem) {
    status_->setStyleSheet(problem ? QStringLiteral("color: #b00020;") : QStringLiteral("color: #1b5e20;"));
    status_words_.show(std::move(message));
}

void PatientsScreen::reload_patients() {
    if (clinic_.store() == nullptr) {
        model_->set_patients({});
        report([] { return tr("No database is open: choose one in Settings."); }, true);
        return;
    }
    try {
        model_->set_patients(clinic_.store()->patients());
    } catch (const std::exception& error) {
        report([why = QString::fromStdString(
                    error.what())] { return tr("The patients cannot be read: %1").arg(why); },
               true);
        return;
    }
    if (clinic_.patient() && !composing_new_) {
        const int row = model_->row_of(clinic_.patient()->id);
        const QModelIndex index = filter_->mapFromSource(model_->index(row, 0));
        if (index.isValid()) {
            const QSignalBlocker blocker(list_->selectionModel());
            list_->setCurrentIndex(index);
        }
    }
}

void PatientsScreen::show_current_patient() {
    if (!composing_new_) {
        show_patient(clinic_.patient());
    }
}

void PatientsScreen::show_patient(const std::optional<sessions::Patient>& patient) {
    form_->set_patient(patient);
    assessments_->setEnabled(patient.has_value());
    runs_->setEnabled(patient.has_value());
    cait_group_->setEnabled(patient.has_value());
    outcomes_group_->setEnabled(patient.has_value());
    if (patient) {
        heading_words_.show(
            [code = QString::fromStdString(patient->code), name = QString::fromStdString(patient->name)] {
                return tr("%1 %2").arg(code, name);
            });
    } else {
        heading_words_.show([] { return tr("New patient"); });
    }
    if (!patient) {
        assessments_->set_assessments({});
        runs_->set_runs({});
        outcomes_chart_->set_progress({});
        pain_rule_->show_rule(std::nullopt);
        return;
    }
    cait_->clear(patient->injured_side.value_or(sessions::Side::kRight));
    try {
        assessments_->set_assessments(clinic_.store()->assessments(patient->id));
    } catch (const std::exception& error) {
        report([why = QString::fromStdString(
                    error.what())] { return tr("The assessments cannot be read: %1").arg(why); },
               true);
    }
    reload_runs();
}

void PatientsScreen::reload_runs() {
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    if (!patient || clinic_.store() == nullptr || composing_new_) {
        runs_->set_runs({});
        return;
    }
    std::vector<sessions::RunRecord> runs;
    try {
        runs = clinic_.store()->runs(patient->id);
    } catch (const std::exception& error) {
        report([why = QString::fromStdString(
                    error.what())] { return tr("The runs cannot be read: %1").arg(why); },
               true);
        return;
    }
    runs_->set_runs(std::move(runs), clinic_.run_in_progress());
    reload_outcomes();
}

void PatientsScreen::reload_outcomes() {
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    if (!patient || clinic_.store() == nullptr || composing_new_) {
        return;
    }
    try {
        const sessions::PatientProgress progress = sessions::patient_progress(*clinic_.store(), patient->id);
        outcomes_chart_->set_progress(progress);
        pain_rule_->show_rule(progress.pain_stop_rule);
    } catch (const std::exception& error) {
        report([why = QString::fromStdString(
                    error.what())] { return tr("Pain and outcomes cannot be read: %1").arg(why); },
               true);
    }
}

void PatientsScreen::record_cait() {
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    const std::optional<sessions::NewCaitRecord> answered = cait_->record();
    if (!patient || clinic_.store() == nullptr || !answered) {
        return;
    }
    try {
        const sessions::CaitRecord stored = clinic_.store()->add_cait(patient->id, *answered);
        cait_->clear(stored.side);
        reload_outcomes();
        report(
            [score = stored.score, left = stored.side == sessions::Side::kLeft] {
                return (left ? tr("CAIT recorded for the left ankle: %1/30.")
                             : tr("CAIT recorded for the right ankle: %1/30."))
                    .arg(score);
            },
            false);
    } catch (const std::exception& error) {
        report([why = QString::fromStdString(
                    error.what())] { return tr("The CAIT was not recorded: %1").arg(why); },
               true);
    }
}

void PatientsScreen::set_pain_rule() {
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    if (!patient || clinic_.store() == nullptr) {
        return;
    }
    const std::optional<int> stop_at = pain_rule_->chosen();
    try {
        clinic_.store()->set_pain_stop_rule(patient->id, stop_at);
    } catch (const std::exception& error) {
        report([why = QString::fromStdString(
                    error.what())] { return tr("The pain stop rule was not set: %1").arg(why); },
               true);
        return;
    }
    clinic_.notify_patients_changed();  // the Run screen holds its ratings against the rule
    report(
        [stop_at] {
            return stop_at ? tr("Pain stop rule set: a session stops when pain reaches %1/10.").arg(*stop_at)
                           : tr("No pain stop rule: sessions are not stopped by a pain rating.");
        },
        false);
}

void PatientsScreen::save_patient() {
    if (clinic_.store() == nullptr) {
        form_->show_problem([] { return tr("No database is open: choose one in Settings."); });
        return;
    }
    const PatientForm::Entry entry = form_->entry();
    if (!entry.problem.isEmpty()) {
        // Checked again when worded again, so that it follows the language.
        form_->show_problem([this] { return form_->entry().problem; });
        return;
    }
    try {
        if (const std::optional<sessions::Patient>& existing = form_->patient()) {
            sessions::Patient changed = *existing;
            changed.code = entry.fields.code;
            changed.name = entry.fields.name;
            changed.birth_year = entry.fields.birth_year;
            changed.sport = entry.fields.sport;
            changed.injured_side = entry.fields.injured_side;
            changed.notes = entry.fields.notes;
            changed.ankle_axis_height_m = entry.fields.ankle_axis_height_m;
            clinic_.store()->update_patient(changed);
            clinic_.notify_patients_changed();
            show_current_patient();
            report([code = QString::fromStdString(changed.code)] { return tr("Saved %1.").arg(code); },
                   false);
        } else {
            const sessions::Patient added = clinic_.store()->add_patient(entry.fields);
            composing_new_ = false;
            clinic_.notify_patients_changed();
            search_->clear();
            clinic_.select_patient(added.id);
            reload_patients();
            report([code = QString::fromStdString(added.code)] { return tr("Added %1.").arg(code); }, false);
        }
    } catch (const std::exception& error) {
        form_->show_problem(QString::fromStdString(error.what()));
    }
}

void PatientsScreen::record_assessment() {
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    if (!patient || clinic_.store() == nullptr) {
        return;
    }
    const std::optional<kinematics::RangeOfMotion> range = assessments_->range();
    if (!range) {
        report(
            [missing = assessments_->unmeasured().join(QStringLiteral(", "))] {
                return tr("Not recorded: measure every direction first (%1 not entered).").arg(missing);
            },
            true);
        return;
    }
    try {
        clinic_.store()->add_assessment(patient->id, *range, assessments_->notes().toStdString());
    } catch (const std::exception& error) {
        report([why = QString::fromStdString(
                    error.what())] { return tr("The assessment was not recorded: %1").arg(why); },
               true);
        return;
    }
    clinic_.notify_assessments_changed();
    report(
        [code = QString::fromStdString(patient->code)] {
            return tr("Assessment recorded: plans for %1 are now checked against it.").arg(code);
        },
        false);
}

}  // namespace talus::ui
