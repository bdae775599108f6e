#pragma once
// A session at a glance as a table (sessions::RunSummary): one row per clinical direction, with how far the
// plan meant to go, how far the run went and the pain-free limit in force when it started. A direction
// the plan never went into, the run never reached or no assessment limited says so in words, never 0°.
#include <QAbstractTableModel>

#include "talus/sessions/run_summary.hpp"

namespace talus::ui {

class RunSummaryModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { kDirection, kPlanned, kReached, kPainFree, kColumnCount };

    explicit RunSummaryModel(QObject* parent = nullptr);

    /// None: no run chosen, the table is empty.
    void set_summary(std::optional<sessions::RunSummary> summary);
    const std::optional<sessions::RunSummary>& summary() const { return summary_; }
    /// The language changed: every cell is worded again.
    void retranslate();

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    /// The cell's words, as the table and the session report show them.
    static QString cell_text(const sessions::DirectionSummary& direction, Column column,
                             bool reached_from_measured);
    static QString header_text(Column column);

  private:
    std::optional<sessions::RunSummary> summary_;
};

}  // namespace talus::ui
