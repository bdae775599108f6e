#include "run/pain_panel.hpp"

#include <exception>

#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

#include "common/key_bindings.hpp"
#include "talus/clinic/clinic.hpp"
#include "talus/clinic/run_service.hpp"

namespace talus::ui {

namespace {

QString pose_text(const kinematics::Angles& clinical_deg) {
    return PainPanel::tr("abduction %1°, dorsiflexion %2°, eversion %3°")
        .arg(clinical_deg.x(), 0, 'f', 1)
        .arg(clinical_deg.y(), 0, 'f', 1)
        .arg(clinical_deg.z(), 0, 'f', 1);
}

}  // namespace

PainPanel::PainPanel(clinic::Clinic& clinic, clinic::RunService& runs, QWidget* parent)
    : QFrame(parent), clinic_(clinic), runs_(runs) {
    setObjectName(QStringLiteral("painPanel"));
    setFrameShape(QFrame::StyledPanel);
    pain_ = new QPushButton(this);
    pain_->setObjectName(QStringLiteral("painButton"));
    pain_->setMinimumHeight(44);
    pain_->setStyleSheet(
        QStringLiteral("#painButton { background: #ef6c00; color: white; font-weight: bold; }"
                       "#painButton:disabled { background: #bdbdbd; }"));
    bind_keys(*pain_, KeyAction::kPain);
    rule_ = new QLabel(this);
    rule_->setWordWrap(true);
    status_ = new QLabel(this);
    status_->setObjectName(QStringLiteral("painStatus"));
    status_->setWordWrap(true);
    status_->setMinimumWidth(120);
    status_words_ = WordedLabel(status_, true);
    rating_label_ = new QLabel(this);
    rating_ = new QSpinBox(this);
    rating_->setRange(sessions::kPainRatingMin, sessions::kPainRatingMax);
    rating_label_->setBuddy(rating_);
    record_rating_ = new QPushButton(this);
    after_label_ = new QLabel(this);
    pain_after_ = new QSpinBox(this);
    pain_after_->setRange(sessions::kPainRatingMin, sessions::kPainRatingMax);
    after_label_->setBuddy(pain_after_);
    record_after_ = new QPushButton(this);

    // Labels wrap, so that the row the panel shares with the checklist fits 1024 px in either language.
    for (QLabel* label : {rating_label_, after_label_}) {
        label->setWordWrap(true);
    }
    rule_->setMinimumWidth(120);
    auto* layout = new QGridLayout(this);
    layout->addWidget(pain_, 0, 0, 2, 1, Qt::AlignTop);
    layout->addWidget(rule_, 0, 1, 1, 3);
    layout->addWidget(status_, 1, 1, 1, 3);
    layout->addWidget(rating_label_, 2, 0, 1, 2);
    layout->addWidget(rating_, 2, 2);
    layout->addWidget(record_rating_, 2, 3);
    layout->addWidget(after_label_, 3, 0, 1, 2);
    layout->addWidget(pain_after_, 3, 2);
    layout->addWidget(record_after_, 3, 3);
    layout->setColumnStretch(1, 1);

    connect(pain_, &QPushButton::clicked, this, &PainPanel::press_pain);
    connect(record_rating_, &QPushButton::clicked, this, &PainPanel::record_rating);
    connect(record_after_, &QPushButton::clicked, this, &PainPanel::record_after);
    connect(&clinic_, &clinic::Clinic::patient_changed, this, &PainPanel::patient_changed);
    connect(&clinic_, &clinic::Clinic::patients_changed, this, &PainPanel::show_rule);
    retranslate();
    update_buttons();
}

void PainPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QFrame::changeEvent(event);
}

void PainPanel::retranslate() {
    pain_->setText(tr("Pai&n: hold"));
    pain_->setToolTip(tr("The patient reports pain: the platform slows to a hold and the pose is logged"));
    rating_label_->setText(tr("Pain now (0-10)"));
    record_rating_->setText(tr("Record the ratin&g"));
    after_label_->setText(tr("Pain after the run (0-10)"));
    record_after_->setText(tr("Record pain aft&er"));
    show_rule();
    status_words_.reword();
}

void PainPanel::show_rule() {
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    const std::optional<int> rule =
        patient && clinic_.store() != nullptr ? clinic_.store()->pain_stop_rule(patient->id) : std::nullopt;
    rule_->setText(rule ? tr("Stop rule: the session stops when pain reaches %1/10.").arg(*rule)
                        : tr("No pain stop rule for this patient (set one on the Patients screen)."));
}

void PainPanel::patient_changed() {
    if (!runs_.running()) {
        // The last run's pain after, and its words, were the patient before's: never recorded for this one.
        pressed_.reset();
        ended_run_.reset();
        status_words_.clear();
    }
    show_rule();
    update_buttons();
}

void PainPanel::run_started() {
    pressed_.reset();
    ended_run_.reset();
    status_words_.clear();
    show_rule();
    update_buttons();
}

void PainPanel::run_ended(const clinic::RunEnding& ending) {
    ended_run_ = ending.run_id;
    // A press still unrated keeps its question; the pain after is asked beside it.
    status_words_.show([run = ending.run_id] {
        return tr("Run %1 ended: ask the patient's pain now and record it as the pain after the run.")
            .arg(run);
    });
    update_buttons();
}

void PainPanel::update_buttons() {
    using device::StreamerState;
    const StreamerState state = runs_.state();
    const bool moving = runs_.running() && state != StreamerState::kStopping;
    pain_->setEnabled(moving);
    rating_->setEnabled(pressed_.has_value());
    record_rating_->setEnabled(pressed_.has_value());
    pain_after_->setEnabled(ended_run_.has_value() && !runs_.running());
    record_after_->setEnabled(ended_run_.has_value() && !runs_.running());
}

void PainPanel::press_pain() {
    QString problem;
    const std::optional<sessions::PainEvent> event = runs_.report_pain(&problem);
    if (!event) {
        status_words_.show([problem] {
            return problem.isEmpty()
                       ? tr("No run is playing.")
                       : tr("The platform is holding, but the pain event could not be stored: %1")
                             .arg(problem);
        });
        update_buttons();
        return;
    }
    pressed_ = event;
    const kinematics::Angles commanded = event->commanded_deg;
    const std::optional<kinematics::Angles> measured = event->measured_deg;
    status_words_.show([commanded, measured] {
        const QString where = measured
                                  ? tr("Pain at %1 (measured %2): the platform is slowing to a hold. "
                                       "Ask the patient's rating and record it.")
                                        .arg(pose_text(commanded), pose_text(*measured))
                                  : tr("Pain at %1: the platform is slowing to a hold. Ask the patient's "
                                       "rating and record it.")
                                        .arg(pose_text(commanded));
        return where;
    });
    update_buttons();
    rating_->setFocus(Qt::OtherFocusReason);
    rating_->selectAll();
}

void PainPanel::record_rating() {
    if (!pressed_ || clinic_.store() == nullptr) {
        return;
    }
    const int rating = rating_->value();
    try {
        const clinic::PainRated rated = runs_.rate_pain(*clinic_.store(), pressed_->id, rating);
        pressed_.reset();
        if (rated.stops_session) {
            const int rule = *rated.stop_rule;
            status_words_.show([rating, rule] {
                return tr("Pain %1/10 reaches the stop rule (%2): the session is stopping, back to neutral.")
                    .arg(rating)
                    .arg(rule);
            });
        } else {
            status_words_.show([rating] {
                return tr("Pain %1/10 recorded. Resume when the patient is ready, or stop.").arg(rating);
            });
        }
    } catch (const std::exception& error) {
        const QString why = QString::fromStdString(error.what());
        status_words_.show([why] { return tr("The rating was not recorded: %1").arg(why); });
    }
    update_buttons();
}

void PainPanel::record_after() {
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    if (!ended_run_ || !patient || clinic_.store() == nullptr) {
        return;
    }
    const int rating = pain_after_->value();
    const std::int64_t run = *ended_run_;
    try {
        clinic_.store()->record_pain(patient->id, run, {std::nullopt, rating});
        ended_run_.reset();
        status_words_.show(
            [rating, run] { return tr("Pain after run %1: %2/10, recorded.").arg(run).arg(rating); });
        clinic_.notify_runs_changed();
    } catch (const std::exception& error) {
        const QString why = QString::fromStdString(error.what());
        status_words_.show([why] { return tr("The pain after the run was not recorded: %1").arg(why); });
    }
    update_buttons();
}

}  // namespace talus::ui
