#pragma once
// The run logs that wait outside the database (clinic/waiting_run_log.hpp) as a table: the run, its
// patient, when the file was made, its size, and whether it can be imported (or why not).
#include <vector>

#include <QAbstractTableModel>

#include "talus/clinic/waiting_run_log.hpp"

namespace talus::ui {

class WaitingRunLogModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Column { kRun, kPatient, kSaved, kSize, kState, kColumnCount };

    explicit WaitingRunLogModel(QObject* parent = nullptr);

    void set_logs(std::vector<clinic::WaitingRunLog> logs);
    void retranslate();
    const std::vector<clinic::WaitingRunLog>& logs() const { return logs_; }
    const clinic::WaitingRunLog& log(int row) const { return logs_.at(static_cast<std::size_t>(row)); }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

  private:
    QString state_text(const clinic::WaitingRunLog& log) const;

    std::vector<clinic::WaitingRunLog> logs_;
};

}  // namespace talus::ui
