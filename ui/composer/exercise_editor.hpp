#pragma once
// The fields of one exercise in clinical words and degrees: the movement, its range (each end also said in
// words, "15° plantarflexion"), speed, repetitions, holds, rest, motion profile; for circumduction both
// ranges, for poses placed by hand a table of them. Every edit is reported at once with the field it
// changed, so the composer can make it one undoable step and revalidate.
#include <array>

#include <QWidget>

#include "talus/sessions/exercise.hpp"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;
class QStackedWidget;
class QTableWidget;

namespace talus::ui {

class ExerciseEditor : public QWidget {
    Q_OBJECT
  public:
    explicit ExerciseEditor(QWidget* parent = nullptr);

    /// Shows an exercise without reporting an edit.
    void set_exercise(const sessions::Exercise& exercise);
    const sessions::Exercise& exercise() const { return exercise_; }

    QComboBox* movement_box() const { return movement_; }
    QDoubleSpinBox* from_box() const { return from_; }
    QDoubleSpinBox* to_box() const { return to_; }
    QDoubleSpinBox* speed_box() const { return speed_; }
    QSpinBox* repetitions_box() const { return repetitions_; }
    QDoubleSpinBox* hold_box() const { return hold_; }
    QDoubleSpinBox* rest_box() const { return rest_; }
    QComboBox* profile_box() const { return profile_; }
    QDoubleSpinBox* acceleration_box() const { return acceleration_; }
    QTableWidget* keyframe_table() const { return keyframes_; }

  signals:
    /// `field` is the plan file's name for what changed ("to_deg", "repetitions", "keyframes", ...).
    void edited(const sessions::Exercise& exercise, const QString& field);

  protected:
    void changeEvent(QEvent* event) override;

  private:
    /// Sets every text of the editor in the current language; the exercise and the choices stay.
    void retranslate();
    QWidget* build_single_axis_page();
    QWidget* build_circumduction_page();
    QWidget* build_keyframes_page();
    void show_fields();
    void show_range_words();
    void commit(const QString& field);
    void change_movement(int index);
    void read_keyframes();
    void fill_keyframe_table();

    sessions::Exercise exercise_;
    bool loading_ = false;
    QFormLayout* form_;
    QFormLayout* single_axis_form_;
    QFormLayout* circumduction_form_;
    std::array<QLabel*, 2> range_to_labels_{};  // "to" between the ends of each circumduction range
    QComboBox* movement_;
    QStackedWidget* pages_;
    QDoubleSpinBox* from_;
    QDoubleSpinBox* to_;
    QLabel* from_words_;
    QLabel* to_words_;
    QDoubleSpinBox* dorsiflexion_from_;
    QDoubleSpinBox* dorsiflexion_to_;
    QDoubleSpinBox* eversion_from_;
    QDoubleSpinBox* eversion_to_;
    QTableWidget* keyframes_;
    QPushButton* add_keyframe_;
    QPushButton* remove_keyframe_;
    QDoubleSpinBox* speed_;
    QLabel* speed_label_;
    QSpinBox* repetitions_;
    QDoubleSpinBox* hold_;
    QDoubleSpinBox* rest_;
    QComboBox* profile_;
    QDoubleSpinBox* acceleration_;
    QLineEdit* notes_;
};

}  // namespace talus::ui
