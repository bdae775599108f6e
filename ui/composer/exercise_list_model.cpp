#include "composer/exercise_list_model.hpp"

#include "common/exercise_wording.hpp"

namespace talus::ui {

ExerciseListModel::ExerciseListModel(const clinic::PlanDocument& document, QObject* parent)
    : QAbstractListModel(parent), document_(document) {
    connect(&document_, &clinic::PlanDocument::about_to_change, this, &ExerciseListModel::begin_change);
    connect(&document_, &clinic::PlanDocument::changed, this, &ExerciseListModel::end_change);
}

void ExerciseListModel::retranslate() {
    if (exercise_count() > 0) {
        emit dataChanged(index(0), index(exercise_count() - 1), {Qt::DisplayRole, Qt::ToolTipRole});
    }
}

void ExerciseListModel::begin_change(const clinic::PlanChange& change) {
    using Kind = clinic::PlanChange::Kind;
    switch (change.kind) {
        case Kind::kInsert:
            beginInsertRows({}, change.row, change.row);
            return;
        case Kind::kRemove:
            beginRemoveRows({}, change.row, change.row);
            return;
        case Kind::kMove:
            // Qt counts the destination in the list before the move, one past the target when moving down.
            beginMoveRows({}, change.row, change.row, {}, change.to > change.row ? change.to + 1 : change.to);
            return;
        case Kind::kReplaceExercise:
            return;
        case Kind::kReplacePlan:
            beginResetModel();
            return;
    }
}

void ExerciseListModel::end_change(const clinic::PlanChange& change) {
    using Kind = clinic::PlanChange::Kind;
    switch (change.kind) {
        case Kind::kInsert:
            endInsertRows();
            break;
        case Kind::kRemove:
            endRemoveRows();
            break;
        case Kind::kMove:
            endMoveRows();
            break;
        case Kind::kReplaceExercise:
            emit dataChanged(index(change.row), index(change.row));
            break;
        case Kind::kReplacePlan:
            endResetModel();
            break;
    }
    emit plan_changed();
}

int ExerciseListModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : exercise_count();
}

QVariant ExerciseListModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= exercise_count()) {
        return {};
    }
    const sessions::Exercise& item = exercise(index.row());
    switch (role) {
        case Qt::DisplayRole:
            return QStringLiteral("%1. %2").arg(index.row() + 1).arg(exercise_summary(item));
        case Qt::ToolTipRole:
            return item.notes.empty() ? exercise_summary(item) : QString::fromStdString(item.notes);
        default:
            return {};
    }
}

}  // namespace talus::ui
