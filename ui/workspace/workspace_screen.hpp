#pragma once
// The workspace screen: the profile's orientational workspace as violin plots against the clinical range,
// beside them the support load's worst leg force along each movement against the actuators' rating, whether
// the range is covered, how far it stays from singular poses, and the paper's requirements as a table.
// Computed off the UI thread, the first time the screen is shown and whenever the profile, the resolution or
// the foot changes.
#include <optional>

#include <QFutureWatcher>
#include <QWidget>

#include "common/wording.hpp"
#include "talus/kinematics/device_profile.hpp"
#include "workspace/workspace_analysis.hpp"

class QComboBox;
class QLabel;
class QTableView;

namespace talus::ui {

class AxisForceChart;
class RequirementsTableModel;
class ViolinChart;

class WorkspaceScreen : public QWidget {
    Q_OBJECT
  public:
    explicit WorkspaceScreen(QWidget* parent = nullptr);

    void set_profile(const kinematics::DeviceProfile& profile);
    /// From the start of an analysis until its result (or its failure) is on screen.
    bool busy() const { return computing_; }
    /// An analysis, or why there is none: what the worker thread hands back.
    struct Outcome {
        std::optional<WorkspaceAnalysis> analysis;
        QString error;
    };
    /// The analysis on screen, once one has finished.
    const std::optional<WorkspaceAnalysis>& analysis() const { return analysis_; }
    ViolinChart* chart() const { return chart_; }
    AxisForceChart* force_chart() const { return force_chart_; }
    QTableView* requirements_view() const { return requirements_view_; }
    RequirementsTableModel* requirements_model() const { return requirements_model_; }
    QLabel* summary() const { return summary_; }
    QComboBox* resolution_box() const { return resolution_; }
    /// Which foot the clinical range and the movements are of (the platform is not mirror-symmetric).
    QComboBox* foot_box() const { return foot_; }

  signals:
    void analysis_shown();

  protected:
    void showEvent(QShowEvent* event) override;
    void changeEvent(QEvent* event) override;

  private:
    /// Sets every text of the screen in the current language, the findings included.
    void retranslate();
    /// The findings of the analysis on screen, in the current language.
    QString findings_text() const;
    void start_analysis();
    void show_analysis();

    std::optional<kinematics::DeviceProfile> profile_;
    std::optional<WorkspaceAnalysis> analysis_;
    QFutureWatcher<Outcome> watcher_;
    bool stale_ = true;
    bool computing_ = false;
    QLabel* heading_;
    WordedLabel heading_words_;
    QLabel* resolution_label_;
    QComboBox* resolution_;
    QLabel* foot_label_;
    QComboBox* foot_;
    ViolinChart* chart_;
    AxisForceChart* force_chart_;
    RequirementsTableModel* requirements_model_;
    QTableView* requirements_view_;
    QLabel* summary_;
    WordedLabel summary_words_;
};

}  // namespace talus::ui
