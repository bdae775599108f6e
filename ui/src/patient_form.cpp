#include "talus/ui/patient_form.hpp"

#include <QComboBox>
#include <QDate>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSpinBox>

namespace talus::ui {

namespace {
constexpr int kUnknownBirthYear = 1899;  // the spin box's minimum, shown as "unknown"
}

PatientForm::PatientForm(QWidget* parent) : QWidget(parent) {
    code_ = new QLineEdit(this);
    code_->setPlaceholderText(tr("e.g. LIM-0042 (no real names here)"));
    // A pseudonymous code: letters, digits and dashes, so it can be typed on any keyboard and in a file name.
    code_->setValidator(
        new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[A-Za-z0-9_-]{0,32}")), code_));
    name_ = new QLineEdit(this);
    birth_year_ = new QSpinBox(this);
    birth_year_->setRange(kUnknownBirthYear, QDate::currentDate().year());
    birth_year_->setSpecialValueText(tr("unknown"));
    sport_ = new QLineEdit(this);
    side_ = new QComboBox(this);
    side_->addItem(tr("not recorded"));
    side_->addItem(tr("left"), QStringLiteral("left"));
    side_->addItem(tr("right"), QStringLiteral("right"));
    notes_ = new QPlainTextEdit(this);
    notes_->setMaximumHeight(70);
    save_ = new QPushButton(tr("Save patient"), this);
    problem_ = new QLabel(this);
    problem_->setStyleSheet(QStringLiteral("color: #b00020;"));
    problem_->setWordWrap(true);
    problem_->hide();

    auto* layout = new QFormLayout(this);
    layout->addRow(tr("Code"), code_);
    layout->addRow(tr("Name"), name_);
    layout->addRow(tr("Year of birth"), birth_year_);
    layout->addRow(tr("Sport"), sport_);
    layout->addRow(tr("Injured side"), side_);
    layout->addRow(tr("Notes"), notes_);
    layout->addRow(problem_);
    layout->addRow(save_);
    connect(save_, &QPushButton::clicked, this, &PatientForm::save_requested);
    set_patient(std::nullopt);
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
    notes_->setPlainText(patient ? QString::fromStdString(patient->notes) : QString());
    save_->setText(patient ? tr("Save changes") : tr("Add patient"));
    show_problem({});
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
    if (result.fields.code.empty()) {
        result.problem = tr("The code is required: a pseudonymous code that identifies the patient.");
    }
    return result;
}

void PatientForm::show_problem(const QString& problem) {
    problem_->setText(problem);
    problem_->setVisible(!problem.isEmpty());
}

}  // namespace talus::ui
