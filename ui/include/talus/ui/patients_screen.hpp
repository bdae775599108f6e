#pragma once
// Patients: search and list, add and edit, record a range-of-motion assessment, and the patient's runs.
// Choosing a patient here makes them the patient of every other screen (through the ClinicContext).
#include <QWidget>

class QLabel;
class QLineEdit;
class QPushButton;
class QSortFilterProxyModel;
class QTableView;
class QTableWidget;

namespace talus::ui {

class ClinicContext;
class PatientForm;
class PatientTableModel;
class RomAssessmentEditor;

class PatientsScreen : public QWidget {
    Q_OBJECT
  public:
    explicit PatientsScreen(ClinicContext* clinic, QWidget* parent = nullptr);

    QLineEdit* search_edit() const { return search_; }
    QTableView* patient_list() const { return list_; }
    QPushButton* new_patient_button() const { return new_patient_; }
    PatientForm* form() const { return form_; }
    RomAssessmentEditor* assessment_editor() const { return assessments_; }
    QTableWidget* run_list() const { return runs_; }
    /// Selects a patient by row of the (filtered) list, as a click would.
    void select_row(int row);

  private:
    void reload_patients();
    void show_current_patient();
    void reload_runs();
    void save_patient();
    void record_assessment();
    void report(const QString& message, bool problem);

    ClinicContext* clinic_;
    PatientTableModel* model_;
    QSortFilterProxyModel* filter_;
    QLineEdit* search_;
    QTableView* list_;
    QPushButton* new_patient_;
    QLabel* heading_;
    QLabel* status_;
    PatientForm* form_;
    RomAssessmentEditor* assessments_;
    QTableWidget* runs_;
};

}  // namespace talus::ui
