#include "patients/patient_form.hpp"

#include <QComboBox>
#include <QDate>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSpinBox>

#include "common/enter_submits.hpp"
#include "common/key_bindings.hpp"

namespace talus::ui {

namespace {
constexpr int kUnknownBirthYear = 1899;  // the spin box's minimum, shown as "unknown"
}

PatientForm::PatientForm(QWidget* parent) : QWidget(parent) {
    code_ = new QLineEdit(this);
    // A pseudonymous code: letters, digits and dashes, so it can be typed on any keyboard and in a file name.
    code_->setValidator(
        new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[A-Za-z0-9_-]{0,32}")), code_));
    name_ = new QLineEdit(this);
    birth_year_ = new QSpinBox(this);
    birth_year_->setRange(kUnknownBirthYear, QDate::currentDate().year());
    sport_ = new QLineEdit(this);
    side_ = new QComboBox(this);
    // Worded in retranslate(), in this order: not recorded, left, right.
    side_->addItem(QString());
    side_->addItem(QString(), QStringLiteral("left"));
    side_->addItem(QString(), QStringLiteral("right"));
    ankle_axis_height_ = new QDoubleSpinBox(this);
    // Whole millimetres in centimetres, up to the store's bound; the minimum means "the profile's".
    ankle_axis_height_->setRange(0.0, sessions::kAnkleAxisHeightMax_m * 100.0);
    ankle_axis_height_->setDecimals(1);
    ankle_axis_height_->setSingleStep(0.5);
    notes_ = new QPlainTextEdit(this);
    notes_->setMaximumHeight(70);
    save_ = new QPushButton(this);
    problem_ = new QLabel(this);
    problem_->setStyleSheet(QStringLiteral("color: #b00020;"));
    problem_->setWordWrap(true);
    problem_->hide();

    layout_ = new QFormLayout(this);
    for (QWidget* field : std::initializer_list<QWidget*>{code_, name_, birth_year_, sport_, side_,
                                                          ankle_axis_height_, notes_}) {
        layout_->addRow(new QLabel(this), field);  // worded in retranslate()
    }
    layout_->addRow(problem_);
    layout_->addRow(save_);
    connect(save_, &QPushButton::clicked, this, &PatientForm::save_requested);
    bind_keys(*save_, KeyAction::kSavePatient);
    // Tab leaves the notes as it leaves every other field; Enter there is a new line, Ctrl+S saves.
    notes_->setTabChangesFocus(true);
    new EnterSubmits(this, {code_, name_, birth_year_, sport_, side_, ankle_axis_height_},
                     [this] { emit save_requested(); });
    set_patient(std::nullopt);
    retranslate();
}

void PatientForm::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void PatientForm::retranslate() {
    const std::pair<QWidget*, QString> rows[] = {
        {code_, tr("Code")},   {name_, tr("Name")},         {birth_year_, tr("Year of birth")},
        {sport_, tr("Sport")}, {side_, tr("Injured side")}, {ankle_axis_height_, tr("Ankle axis height")},
        {notes_, tr("Notes")},
    };
    for (const auto& [field, text] : rows) {
        if (auto* label = qobject_cast<QLabel*>(layout_->labelForField(field))) {
            label->setText(text);
        }
    }
    code_->setPlaceholderText(tr("e.g. LIM-0042 (no real names here)"));
    birth_year_->setSpecialValueText(tr("unknown"));
    ankle_axis_height_->setSpecialValueText(tr("the device's"));
    ankle_axis_height_->setSuffix(tr(" cm"));
    ankle_axis_height_->setToolTip(tr(
        "The ankle's axis (the tip of the outer ankle bone) above the foot plate. The platform turns below "
        "the foot, so the higher the ankle, the farther each pose pulls it off its axis; plans are checked "
        "for it."));
    side_->setItemText(0, tr("not recorded"));
    side_->setItemText(side_->findData(QStringLiteral("left")), tr("left"));
    side_->setItemText(side_->findData(QStringLiteral("right")), tr("right"));
    save_->setText(patient_ ? tr("&Save changes") : tr("&Add patient"));
    show_problem_words();
}

void PatientForm::set_patient(const std::optional<sessions::Patient>& patient) {
    patient_ = patient;
    code_->setText(patient ? QString::fromStdString(patient->code) : QString());
    name_->setText(patient ? QString::fromStdString(patient->name) : QString());
    birth_year_->setValue(patient && patient->birth_year ? *patient->birth_year : kUnknownBirthYear);
    sport_->setText(patient ? QString::fromStdString(patient->sport) : QString());
    int side_index = 0;
    if (patient && patient->injured_side) {
        side_index = *patient->injured_side == sessions::Side::kLeft ? 1 : 2;
    }
    side_->setCurrentIndex(side_index);
    ankle_axis_height_->setValue(
        patient && patient->ankle_axis_height_m ? *patient->ankle_axis_height_m * 100.0 : 0.0);
    notes_->setPlainText(patient ? QString::fromStdString(patient->notes) : QString());
    save_->setText(patient ? tr("&Save changes") : tr("&Add patient"));
    show_problem(Wording());
}

PatientForm::Entry PatientForm::entry() const {
    Entry result;
    result.fields.code = code_->text().trimmed().toStdString();
    result.fields.name = name_->text().trimmed().toStdString();
    if (birth_year_->value() != kUnknownBirthYear) {
        result.fields.birth_year = birth_year_->value();
    }
    result.fields.sport = sport_->text().trimmed().toStdString();
    const QString side = side_->currentData().toString();
    if (!side.isEmpty()) {
        result.fields.injured_side = sessions::side_from_name(side.toStdString());
    }
    result.fields.notes = notes_->toPlainText().toStdString();
    if (ankle_axis_height_->value() > ankle_axis_height_->minimum()) {
        result.fields.ankle_axis_height_m = ankle_axis_height_->value() / 100.0;
    }
    if (result.fields.code.empty()) {
        result.problem = tr("The code is required: a pseudonymous code that identifies the patient.");
    }
    return result;
}

void PatientForm::show_problem(const QString& problem) {
    show_problem(problem.isEmpty() ? Wording() : fixed_wording(problem));
}

void PatientForm::show_problem(Wording problem) {
    problem_words_ = std::move(problem);
    show_problem_words();
}

void PatientForm::show_problem_words() {
    const QString text = problem_words_ ? problem_words_() : QString();
    problem_->setText(text);
    problem_->setVisible(!text.isEmpty());
}

}  // namespace talus::ui
