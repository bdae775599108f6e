#pragma once
// Recording a range-of-motion assessment: the pain-free range per movement, entered as the clinician
// measures it (degrees of dorsiflexion, of plantarflexion, ...), with the patient's earlier assessments
// below. Every field starts empty ("—") and must be measured: a form that started filled in (with the
// device's range, or the last assessment) could be recorded untouched as a pain-free range nobody measured.
#include <array>
#include <optional>
#include <vector>

#include <QStringList>
#include <QWidget>

#include "talus/kinematics/device_profile.hpp"
#include "talus/sessions/rom_assessment.hpp"

class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace talus::ui {

class RomAssessmentEditor : public QWidget {
    Q_OBJECT
  public:
    /// The six directions, each a magnitude in degrees.
    enum Direction {
        kDorsiflexion,
        kPlantarflexion,
        kEversion,
        kInversion,
        kAbduction,
        kAdduction,
        kDirections
    };

    explicit RomAssessmentEditor(QWidget* parent = nullptr);

    /// The earlier assessments, oldest first, listed newest on top; the fields and the note are emptied.
    void set_assessments(const std::vector<sessions::RomAssessment>& assessments);
    /// "Goniometer", or "Device, jogged at 5°/s": where an assessment's numbers came from.
    static QString source_text(const sessions::AssessmentOrigin& origin);
    /// The directions not entered yet, by name in the current language (empty when all are).
    QStringList unmeasured() const;
    /// The fields as a signed range per axis (pose.hpp's convention); nothing while one is not entered.
    std::optional<kinematics::RangeOfMotion> range() const;
    QString notes() const;

    QDoubleSpinBox* direction_box(Direction direction) const { return boxes_[direction]; }
    QPushButton* record_button() const { return record_; }
    QLineEdit* notes_edit() const { return notes_; }
    QTableWidget* history() const { return history_; }

  signals:
    void record_requested();

  protected:
    void changeEvent(QEvent* event) override;

  private:
    /// Sets every text of the editor in the current language; the values typed stay.
    void retranslate();

    std::array<QDoubleSpinBox*, kDirections> boxes_{};
    std::array<QLabel*, kDirections> box_labels_{};
    QLabel* intro_;
    QLineEdit* notes_;
    QPushButton* record_;
    QTableWidget* history_;
};

}  // namespace talus::ui
