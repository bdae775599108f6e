#include "talus/ui/exercise_list_model.hpp"

#include <algorithm>

#include "talus/ui/exercise_wording.hpp"

namespace talus::ui {

ExerciseListModel::ExerciseListModel(QObject* parent) : QAbstractListModel(parent) {}

void ExerciseListModel::set_plan(sessions::SessionPlan plan) {
    beginResetModel();
    plan_ = std::move(plan);
    endResetModel();
    emit plan_changed();
}

void ExerciseListModel::retranslate() {
    if (exercise_count() > 0) {
        emit dataChanged(index(0), index(exercise_count() - 1), {Qt::DisplayRole, Qt::ToolTipRole});
    }
}

void ExerciseListModel::insert_exercise(int row, sessions::Exercise exercise) {
    row = std::clamp(row, 0, exercise_count());
    beginInsertRows({}, row, row);
    plan_.exercises.insert(plan_.exercises.begin() + row, std::move(exercise));
    endInsertRows();
    emit plan_changed();
}

void ExerciseListModel::remove_exercise(int row) {
    if (row < 0 || row >= exercise_count()) {
        return;
    }
    beginRemoveRows({}, row, row);
    plan_.exercises.erase(plan_.exercises.begin() + row);
    endRemoveRows();
    emit plan_changed();
}

void ExerciseListModel::move_exercise(int from, int to) {
    if (from < 0 || from >= exercise_count() || to < 0 || to >= exercise_count() || from == to) {
        return;
    }
    // Qt counts the destination in the list before the move, one past the target when moving down.
    beginMoveRows({}, from, from, {}, to > from ? to + 1 : to);
    sessions::Exercise moved = std::move(plan_.exercises[static_cast<std::size_t>(from)]);
    plan_.exercises.erase(plan_.exercises.begin() + from);
    plan_.exercises.insert(plan_.exercises.begin() + to, std::move(moved));
    endMoveRows();
    emit plan_changed();
}

void ExerciseListModel::replace_exercise(int row, sessions::Exercise exercise) {
    if (row < 0 || row >= exercise_count()) {
        return;
    }
    plan_.exercises[static_cast<std::size_t>(row)] = std::move(exercise);
    emit dataChanged(index(row), index(row));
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
