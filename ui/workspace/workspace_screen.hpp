#pragma once
// The workspace screen: the profile's orientational workspace as violin plots against the clinical range,
// whether the range is covered, and how far it stays from singular poses. Computed off the UI thread, the
// first time the screen is shown and whenever the profile, the resolution or the foot changes.
#include <optional>

#include <QFutureWatcher>
#include <QWidget>

#include "common/wording.hpp"
#include "talus/kinematics/device_profile.hpp"
#include "workspace/workspace_analysis.hpp"

class QComboBox;
class QLabel;

namespace talus::ui {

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
    QLabel* summary_;
    WordedLabel summary_words_;
};

}  // namespace talus::ui
