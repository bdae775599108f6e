#pragma once
// The fields of one patient: pseudonymous code, name, year of birth, sport, injured side, the height of the
// ankle's axis above the foot plate (in cm; none: the device profile's) and notes. Says
// what is wrong with what was typed before anything reaches the database.
#include <optional>

#include <QWidget>

#include "common/wording.hpp"
#include "talus/sessions/patient.hpp"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QSpinBox;

namespace talus::ui {

class PatientForm : public QWidget {
    Q_OBJECT
  public:
    explicit PatientForm(QWidget* parent = nullptr);

    /// Shows a patient to edit, or empty fields for a new one.
    void set_patient(const std::optional<sessions::Patient>& patient);
    const std::optional<sessions::Patient>& patient() const { return patient_; }
    /// The fields as typed; empty `problem` when they can be saved.
    struct Entry {
        sessions::NewPatient fields;
        QString problem;
    };
    Entry entry() const;
    void show_problem(const QString& problem);
    /// The same, worded again when the language changes (and hidden if it then says nothing).
    void show_problem(Wording problem);

    QLineEdit* code_edit() const { return code_; }
    QLineEdit* name_edit() const { return name_; }
    QSpinBox* birth_year_box() const { return birth_year_; }
    QLineEdit* sport_edit() const { return sport_; }
    QComboBox* side_box() const { return side_; }
    /// Centimetres; its minimum (0) reads "the device's": the profile's height is used.
    QDoubleSpinBox* ankle_axis_height_box() const { return ankle_axis_height_; }
    QPlainTextEdit* notes_edit() const { return notes_; }
    QPushButton* save_button() const { return save_; }
    QLabel* problem_label() const { return problem_; }

  signals:
    void save_requested();

  protected:
    void changeEvent(QEvent* event) override;

  private:
    /// Sets every text of the form in the current language; what was typed stays.
    void retranslate();
    void show_problem_words();

    std::optional<sessions::Patient> patient_;
    Wording problem_words_;
    QFormLayout* layout_;
    QLineEdit* code_;
    QLineEdit* name_;
    QSpinBox* birth_year_;
    QLineEdit* sport_;
    QComboBox* side_;
    QDoubleSpinBox* ankle_axis_height_;
    QPlainTextEdit* notes_;
    QPushButton* save_;
    QLabel* problem_;
};

}  // namespace talus::ui
