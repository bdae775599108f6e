#include "run/pre_session_checklist.hpp"

#include <QCheckBox>
#include <QEvent>
#include <QGridLayout>
#include <QLabel>
#include <QSpinBox>

#include "talus/clinic/clinic.hpp"
#include "talus/sessions/pain_rating.hpp"

namespace talus::ui {

namespace {
constexpr int kNotRated = -1;
}

PreSessionChecklistPanel::PreSessionChecklistPanel(clinic::Clinic& clinic, QWidget* parent)
    : QGroupBox(parent), clinic_(clinic) {
    setObjectName(QStringLiteral("preSessionChecklist"));
    strapped_ = new QCheckBox(this);
    limits_ = new QCheckBox(this);
    pain_label_ = new QLabel(this);
    pain_before_ = new QSpinBox(this);
    pain_before_->setRange(kNotRated, sessions::kPainRatingMax);
    pain_before_->setValue(kNotRated);
    pain_label_->setBuddy(pain_before_);
    reason_ = new QLabel(this);
    reason_->setObjectName(QStringLiteral("checklistReason"));
    reason_->setWordWrap(true);
    reason_->setMinimumWidth(160);  // wraps rather than widen the window
    reason_->setStyleSheet(QStringLiteral("color: #8a4b00;"));

    auto* layout = new QGridLayout(this);
    // One answer a line, so that the row it shares with the Pain panel fits 1024 px in either language.
    layout->addWidget(strapped_, 0, 0, 1, 2);
    layout->addWidget(limits_, 1, 0, 1, 2);
    layout->addWidget(pain_label_, 2, 0);
    layout->addWidget(pain_before_, 2, 1, Qt::AlignLeft);
    layout->addWidget(reason_, 3, 0, 1, 2);
    layout->setColumnStretch(1, 1);

    for (QCheckBox* box : {strapped_, limits_}) {
        connect(box, &QCheckBox::toggled, this, &PreSessionChecklistPanel::hand_answers);
    }
    connect(pain_before_, &QSpinBox::valueChanged, this, &PreSessionChecklistPanel::hand_answers);
    connect(&clinic_, &clinic::Clinic::checklist_changed, this, [this] {
        show_answers();
        emit changed();
    });
    show_answers();
    retranslate();
}

void PreSessionChecklistPanel::hand_answers() {
    clinic::PreSessionChecklist answers;
    answers.foot_strapped = strapped_->isChecked();
    answers.limits_confirmed_today = limits_->isChecked();
    if (pain_before_->value() != kNotRated) {
        answers.pain_before = pain_before_->value();
    }
    clinic_.answer_checklist(answers);  // checklist_changed follows when they differ
}

void PreSessionChecklistPanel::show_answers() {
    const clinic::PreSessionChecklist& answers = clinic_.checklist_answers();
    const QSignalBlocker strapped(strapped_);
    const QSignalBlocker limits(limits_);
    const QSignalBlocker pain(pain_before_);
    strapped_->setChecked(answers.foot_strapped);
    limits_->setChecked(answers.limits_confirmed_today);
    pain_before_->setValue(answers.pain_before.value_or(kNotRated));
}

void PreSessionChecklistPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QGroupBox::changeEvent(event);
}

void PreSessionChecklistPanel::retranslate() {
    setTitle(tr("Before Start"));
    strapped_->setText(tr("Foot strappe&d"));
    limits_->setText(tr("Pain-free &limits confirmed today"));
    pain_label_->setText(tr("Pain &before the run (0-10)"));
    pain_before_->setSpecialValueText(tr("not rated"));
    pain_before_->setToolTip(tr("The patient's pain now, 0 (none) to 10 (the worst imaginable)"));
    if (run_in_progress_) {
        show_run_in_progress();
    } else {
        show_reason(foot_confirmed_, pain_stop_rule_);
    }
}

clinic::PreSessionChecklist PreSessionChecklistPanel::checklist(bool foot_confirmed) const {
    clinic::PreSessionChecklist answers = clinic_.checklist_answers();
    answers.foot_side_confirmed = foot_confirmed;
    return answers;
}

void PreSessionChecklistPanel::show_run_in_progress() {
    run_in_progress_ = true;
    reason_->setText(tr("Answered for the run in progress; the next run asks again."));
    reason_->setToolTip(reason_->text());
}

void PreSessionChecklistPanel::show_reason(bool foot_confirmed, const std::optional<int>& pain_stop_rule) {
    foot_confirmed_ = foot_confirmed;
    pain_stop_rule_ = pain_stop_rule;
    run_in_progress_ = false;
    const QString why = clinic::checklist_refusal(checklist(foot_confirmed), pain_stop_rule);
    reason_->setText(why.isEmpty() ? tr("Checklist complete.") : tr("Start is off: %1").arg(why));
    reason_->setToolTip(reason_->text());
}

void PreSessionChecklistPanel::set_answers(const clinic::PreSessionChecklist& answers) {
    clinic_.answer_checklist(answers);
}

}  // namespace talus::ui
