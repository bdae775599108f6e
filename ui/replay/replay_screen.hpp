#pragma once
// Replay and progress: a patient's runs; a run replayed in the 3D view with scrubbing; the leg lengths
// commanded against measured; the patient's ranges over time; export of a run to CSV and of a session report
// to PDF.
#include <cstdint>
#include <memory>
#include <optional>

#include <QWidget>

#include "common/wording.hpp"
#include "talus/sessions/patient_progress.hpp"
#include "talus/sessions/replay.hpp"

class QComboBox;
class QGroupBox;
class QLabel;
class QCheckBox;
class QListWidget;
class QPushButton;
class QTabWidget;
class QTableView;

namespace talus::clinic {
class Clinic;
}

namespace talus::ui {

class RunTable;
class LegLengthChart;
class PlatformView;
class PlaybackBar;
class PosePlayback;
class OutcomeProgressChart;
class RangeProgressChart;
class RunSummaryModel;

class ReplayScreen : public QWidget {
    Q_OBJECT
  public:
    explicit ReplayScreen(clinic::Clinic& clinic, QWidget* parent = nullptr);

    /// Each returns what went wrong (what is shown stays as it was), or an empty string.
    QString load_run(std::int64_t run_id);
    QString export_csv(const QString& path) const;
    QString export_pdf(const QString& path) const;

    /// The run shown, if any.
    const sessions::RunReplay* replay() const { return replay_.get(); }
    RunTable* run_list() const { return runs_; }
    QListWidget* event_list() const { return events_; }
    /// Off by default: the device layer's engineering notes (EventKind::kDevice) are listed only when asked.
    QCheckBox* device_details_box() const { return device_details_; }
    PlatformView* view() const { return view_; }
    PosePlayback* playback() const { return playback_; }
    PlaybackBar* playback_bar() const { return playback_bar_; }
    LegLengthChart* length_chart() const { return chart_; }
    RangeProgressChart* progress_chart() const { return progress_chart_; }
    OutcomeProgressChart* outcome_chart() const { return outcome_chart_; }
    /// The patient's range over time, pain and CAIT over time, and the chosen run at a glance.
    QTabWidget* progress_tabs() const { return progress_tabs_; }
    RunSummaryModel* summary_model() const { return summary_model_; }
    /// Beside the table: which assessment its limits are, and the pain recorded with the run.
    QLabel* summary_notes() const { return summary_notes_; }
    QLabel* status_label() const { return status_; }

  protected:
    void changeEvent(QEvent* event) override;

  private:
    /// Sets every text of the screen in the current language; the run on screen and its playback stay.
    void retranslate();
    /// The run's events, one line each, in the current language.
    void show_events();
    QWidget* build_run_column();
    void reload_runs();
    void reload_progress();
    QWidget* build_progress_tabs();
    /// The chosen run at a glance, from its patient's progress (which need not be the patient chosen now).
    void show_summary();
    /// With no run chosen, the stroke limits and the platform are those of the profile in use.
    void show_profile_until_a_run_is_chosen();
    void report(Wording message, bool problem);

    clinic::Clinic& clinic_;
    std::unique_ptr<sessions::RunReplay> replay_;
    std::optional<sessions::PatientProgress> progress_;
    QLabel* title_;
    WordedLabel title_words_;
    QLabel* status_;
    WordedLabel status_words_;
    QGroupBox* runs_group_;
    QLabel* events_label_;
    RunTable* runs_;
    QListWidget* events_;
    QCheckBox* device_details_;
    QPushButton* export_csv_;
    QPushButton* export_pdf_;
    QComboBox* movement_;
    PlatformView* view_;
    PosePlayback* playback_;
    PlaybackBar* playback_bar_;
    LegLengthChart* chart_;
    RangeProgressChart* progress_chart_;
    OutcomeProgressChart* outcome_chart_;
    QTabWidget* progress_tabs_;
    RunSummaryModel* summary_model_;
    QTableView* summary_table_;
    QLabel* summary_notes_;
    WordedLabel summary_notes_words_;
};

}  // namespace talus::ui
