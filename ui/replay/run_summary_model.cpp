#include "replay/run_summary_model.hpp"

#include "common/clinical_labels.hpp"

namespace talus::ui {

namespace {

QString degrees_text(double angle_deg) {
    return RunSummaryModel::tr("%1°").arg(angle_deg, 0, 'f', 1);
}

}  // namespace

RunSummaryModel::RunSummaryModel(QObject* parent) : QAbstractTableModel(parent) {}

void RunSummaryModel::set_summary(std::optional<sessions::RunSummary> summary) {
    beginResetModel();
    summary_ = std::move(summary);
    endResetModel();
}

void RunSummaryModel::retranslate() {
    emit headerDataChanged(Qt::Horizontal, 0, kColumnCount - 1);
    if (rowCount() > 0) {
        emit dataChanged(index(0, 0), index(rowCount() - 1, kColumnCount - 1), {Qt::DisplayRole});
    }
}

int RunSummaryModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() || !summary_ ? 0 : static_cast<int>(summary_->directions.size());
}

int RunSummaryModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

QString RunSummaryModel::header_text(Column column) {
    switch (column) {
        case kDirection:
            return tr("Direction");
        case kPlanned:
            return tr("Planned");
        case kReached:
            return tr("Reached");
        case kPainFree:
            return tr("Pain-free limit at the time");
        case kColumnCount:
            break;
    }
    return {};
}

QVariant RunSummaryModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole || section < 0 || section >= kColumnCount) {
        return {};
    }
    return header_text(static_cast<Column>(section));
}

QString RunSummaryModel::cell_text(const sessions::DirectionSummary& direction, Column column,
                                   bool reached_from_measured) {
    switch (column) {
        case kDirection:
            return direction_movement(static_cast<kinematics::Axis>(direction.axis), direction.sign);
        case kPlanned:
            return direction.planned_deg ? degrees_text(*direction.planned_deg) : tr("not planned");
        case kReached:
            if (!direction.reached_deg) {
                return tr("not reached");
            }
            return reached_from_measured ? tr("%1 (measured)").arg(degrees_text(*direction.reached_deg))
                                         : tr("%1 (commanded)").arg(degrees_text(*direction.reached_deg));
        case kPainFree:
            return direction.pain_free_deg ? degrees_text(*direction.pain_free_deg) : tr("not assessed");
        case kColumnCount:
            break;
    }
    return {};
}

QVariant RunSummaryModel::data(const QModelIndex& index, int role) const {
    if (!summary_ || !index.isValid() || index.row() >= rowCount() || role != Qt::DisplayRole) {
        return {};
    }
    return cell_text(summary_->directions[static_cast<std::size_t>(index.row())],
                     static_cast<Column>(index.column()), summary_->reached_from_measured);
}

}  // namespace talus::ui
