#include "settings/waiting_run_log_model.hpp"

#include <QBrush>
#include <QColor>
#include <QDateTime>
#include <QLocale>

namespace talus::ui {

WaitingRunLogModel::WaitingRunLogModel(QObject* parent) : QAbstractTableModel(parent) {}

void WaitingRunLogModel::set_logs(std::vector<clinic::WaitingRunLog> logs) {
    beginResetModel();
    logs_ = std::move(logs);
    endResetModel();
}

void WaitingRunLogModel::retranslate() {
    emit headerDataChanged(Qt::Horizontal, 0, kColumnCount - 1);
    if (rowCount() > 0) {
        emit dataChanged(index(0, 0), index(rowCount() - 1, kColumnCount - 1));
    }
}

int WaitingRunLogModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(logs_.size());
}

int WaitingRunLogModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

QString WaitingRunLogModel::state_text(const clinic::WaitingRunLog& log) const {
    using Blocker = clinic::WaitingRunLog::Blocker;
    switch (log.blocker()) {
        case Blocker::kNone:
            return tr("Ready to import");
        case Blocker::kUnreadable:
            return tr("Cannot be read: %1").arg(QString::fromStdString(log.file.problem));
        case Blocker::kStillWritten:
        case Blocker::kRunPlaying:
            return tr("Its run is playing now: import it once the run has ended");
        case Blocker::kRunNotHere:
            return tr("Run %1 is not in this database").arg(log.file.header.run_id);
    }
    return {};
}

QVariant WaitingRunLogModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) {
        return {};
    }
    const clinic::WaitingRunLog& item = log(index.row());
    if (role == Qt::ForegroundRole && index.column() == kState &&
        item.blocker() != clinic::WaitingRunLog::Blocker::kNone) {
        return QBrush(QColor(0xb3, 0x26, 0x1e));
    }
    if (role == Qt::ToolTipRole) {
        return QString::fromStdString(item.file.file.string());
    }
    if (role != Qt::DisplayRole) {
        return {};
    }
    switch (index.column()) {
        case kRun:
            return item.file.problem.empty() ? QVariant(static_cast<qlonglong>(item.file.header.run_id))
                                             : QVariant(QString());
        case kPatient:
            return item.run ? QString::fromStdString(item.run->patient_code) : QString();
        case kSaved: {
            const QDateTime made =
                QDateTime::fromString(QString::fromStdString(item.file.header.created_at), Qt::ISODate);
            return made.isValid() ? QLocale().toString(made.toLocalTime(), QLocale::ShortFormat) : QString();
        }
        case kSize:
            return QLocale().formattedDataSize(static_cast<qint64>(item.file.size_bytes));
        case kState:
            return state_text(item);
        default:
            return {};
    }
}

QVariant WaitingRunLogModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return {};
    }
    switch (section) {
        case kRun:
            return tr("Run");
        case kPatient:
            return tr("Patient");
        case kSaved:
            return tr("Saved");
        case kSize:
            return tr("Size");
        case kState:
            return tr("State");
        default:
            return {};
    }
}

}  // namespace talus::ui
