#pragma once
// The session composer: start from a protocol template or from nothing, list the exercises (add, remove,
// reorder, duplicate, all undoable), edit each in clinical words, and see at once whether the plan can be
// run: a timeline marks every invalid stretch (a click says which limit, by how much and the suggested fix),
// plots show the three leg lengths against the stroke limits, the hardest-working actuator's force against
// its rating and how far the ankle's axis is carried off its place against the profile's bound, and the 3D
// view plays the plan back (with the ankle's axis marked).
// Plans are saved as files and in the database for the patient. The plan, its undo steps and its file are
// the clinic::PlanDocument the main window owns; this screen shows it and edits it.
#include <memory>
#include <optional>
#include <vector>

#include <QWidget>

#include "common/wording.hpp"
#include "talus/clinic/plan_template.hpp"
#include "talus/clinic/violation_stretch.hpp"
#include "talus/sessions/session_plan.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QListView;
class QPushButton;
class QSpinBox;
class QSplitter;
class QTabWidget;

namespace talus::clinic {
class Clinic;
class PlanDocument;
}  // namespace talus::clinic

namespace talus::ui {

class BoundedTraceChart;
class ExerciseEditor;
class ExerciseListModel;
class LegLengthChart;
class PlanChecker;
class PlatformView;
class PlaybackBar;
class PosePlayback;
class SessionTimeline;
struct PlanCheck;

class ComposerScreen : public QWidget {
    Q_OBJECT
  public:
    ComposerScreen(clinic::Clinic& clinic, clinic::PlanDocument& document, QWidget* parent = nullptr);

    const sessions::SessionPlan& plan() const;
    clinic::PlanDocument& document() const { return document_; }
    ExerciseListModel* model() const { return model_; }
    QListView* exercise_list() const { return list_; }
    ExerciseEditor* editor() const { return editor_; }
    SessionTimeline* timeline() const { return timeline_; }
    LegLengthChart* length_chart() const { return chart_; }
    /// The worst leg force along the session against the actuators' rating (newtons).
    BoundedTraceChart* force_chart() const { return force_chart_; }
    /// The ankle axis' shift along the session against the profile's bound (centimetres).
    BoundedTraceChart* ankle_shift_chart() const { return ankle_shift_chart_; }
    /// The three plots, one a tab: leg lengths, actuator force, ankle shift.
    QTabWidget* chart_tabs() const { return chart_tabs_; }
    PlanChecker* checker() const { return checker_; }
    PlatformView* view() const { return view_; }
    PosePlayback* playback() const { return playback_; }
    QComboBox* template_box() const { return templates_; }
    QLabel* validation_status() const { return status_; }
    QLabel* violation_details() const { return details_; }
    QPushButton* apply_fix_button() const { return apply_fix_; }
    QPushButton* add_button() const { return add_; }
    QPushButton* duplicate_button() const { return duplicate_; }
    QPushButton* remove_button() const { return remove_; }
    QPushButton* up_button() const { return up_; }
    QPushButton* down_button() const { return down_; }
    QPushButton* use_for_run_button() const { return use_for_run_; }
    QPushButton* undo_button() const { return undo_button_; }
    QPushButton* redo_button() const { return redo_button_; }
    QLabel* title() const { return title_; }
    PlaybackBar* playback_bar() const { return playback_bar_; }
    QPushButton* start_from_template_button() const { return start_from_template_; }
    QPushButton* new_empty_plan_button() const { return new_empty_plan_; }
    QPushButton* open_file_button() const { return open_file_; }
    QPushButton* save_file_button() const { return save_file_; }
    QPushButton* save_for_patient_button() const { return save_stored_; }
    QPushButton* open_stored_button() const { return open_stored_; }
    QComboBox* stored_plans_box() const { return stored_plans_; }

    int current_row() const;
    void select_row(int row);
    /// True when the newest check of the plan as it is now found every sample valid.
    bool plan_is_valid() const;

    /// Each returns an empty string on success, or what went wrong (the plan on screen is then unchanged).
    QString start_from_template(int template_index);
    QString open_plan_file(const QString& path);
    QString save_plan_file(const QString& path);
    QString save_to_database();
    QString open_stored_plan(std::int64_t plan_id);
    /// Asks for a file (the plan's own first), and saves there; a cancelled choice is "not saved".
    QString choose_file_and_save();

    /// Template files found (compiled-in ones under ":/protocols"), in the template box's order.
    QStringList template_files() const;

  signals:
    void plan_checked(bool valid);

  protected:
    void changeEvent(QEvent* event) override;

  private:
    /// Sets every text of the screen in the current language. The plan, its undo history, the selection,
    /// the file name and what is being typed stay as they are; the check's findings are worded again.
    void retranslate();
    /// The exercises and invalid stretches of a check, named for the timeline in the current language.
    void show_check_on_timeline(const PlanCheck& check);
    /// The force and the ankle shift along the session, with their bounds and the stretches over them.
    void show_margins(const PlanCheck& check);
    /// The margin plots' and their tabs' names in the current language.
    void retranslate_margins();
    QWidget* build_file_bar();
    QWidget* build_plan_settings();
    QWidget* build_exercise_list();
    QWidget* build_validation_panel();
    /// Before the plan on screen is replaced: unsaved edits are saved, discarded, or kept by Cancel, as the
    /// user answers. True when the plan may be replaced (clean, saved or discarded).
    bool unsaved_edits_settled();
    /// Saves to the plan's file, else for the patient, else to a file the user chooses.
    QString save_where_it_belongs();
    void find_templates();
    void reload_stored_plans();
    void show_undo_state();
    void show_plan_settings();
    void edit_plan_settings(const QString& field);
    void add_exercise();
    void duplicate_exercise();
    void remove_exercise();
    void move_exercise(int delta);
    void show_current_exercise();
    void request_check();
    void show_check(const std::shared_ptr<const PlanCheck>& check);
    /// Shows the stretch at `index` of the timeline with every limit it breaks, and goes to it.
    void select_violation(int index);
    /// Of the selected stretch's causes, the first a suggested setting removes; null when none does.
    const sessions::Violation* cause_to_fix() const;
    void apply_selected_suggestion();
    void update_buttons();
    void update_title();

    clinic::Clinic& clinic_;
    clinic::PlanDocument& document_;
    ExerciseListModel* model_;
    PlanChecker* checker_;
    bool loading_settings_ = false;
    std::vector<clinic::PlanTemplate> templates_found_;
    /// The newest check's stretches, as the timeline shows them; selected_violation_ is one of them.
    std::vector<clinic::ViolationStretch> stretches_;
    int selected_violation_ = -1;
    /// Whether the findings show the checker's numbers too (the Details link), for every stretch chosen.
    bool engineering_shown_ = false;
    int row_before_reset_ = -1;

    QLabel* title_;
    QPushButton* start_from_template_;
    QPushButton* new_empty_plan_;
    QPushButton* open_file_;
    QPushButton* save_file_;
    QPushButton* open_stored_;
    QPushButton* save_stored_;
    QPushButton* undo_button_;
    QPushButton* redo_button_;
    QLabel* plan_name_label_;
    QLabel* rate_label_;
    QLabel* glide_label_;
    QGroupBox* exercises_group_;
    QGroupBox* editor_group_;
    QGroupBox* validation_group_;
    QComboBox* templates_;
    QComboBox* stored_plans_;
    QLineEdit* name_;
    QDoubleSpinBox* rate_;
    QDoubleSpinBox* transition_speed_;
    QCheckBox* warm_up_;
    QSpinBox* warm_up_repetitions_;
    QDoubleSpinBox* warm_up_fraction_;
    QListView* list_;
    QPushButton* add_;
    QPushButton* duplicate_;
    QPushButton* remove_;
    QPushButton* up_;
    QPushButton* down_;
    ExerciseEditor* editor_;
    QLabel* status_;
    WordedLabel status_words_;
    SessionTimeline* timeline_;
    QLabel* details_;
    WordedLabel details_words_;
    QPushButton* apply_fix_;
    QPushButton* use_for_run_;
    LegLengthChart* chart_;
    BoundedTraceChart* force_chart_;
    BoundedTraceChart* ankle_shift_chart_;
    QTabWidget* chart_tabs_;
    PlatformView* view_;
    PosePlayback* playback_;
    PlaybackBar* playback_bar_;
};

}  // namespace talus::ui
