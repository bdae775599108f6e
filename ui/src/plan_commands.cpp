#include "talus/ui/plan_commands.hpp"

#include <QCoreApplication>

#include "talus/ui/exercise_list_model.hpp"

namespace talus::ui {

AddExerciseCommand::AddExerciseCommand(ExerciseListModel* model, int row, sessions::Exercise exercise,
                                       const QString& text)
    : QUndoCommand(text), model_(model), row_(row), exercise_(std::move(exercise)) {}

void AddExerciseCommand::redo() {
    model_->insert_exercise(row_, exercise_);
}
void AddExerciseCommand::undo() {
    model_->remove_exercise(row_);
}

RemoveExerciseCommand::RemoveExerciseCommand(ExerciseListModel* model, int row)
    // Each command's words are filed (by lupdate) under the command's own name: looked up there.
    : QUndoCommand(
          QCoreApplication::translate("talus::ui::RemoveExerciseCommand", "Remove exercise %1").arg(row + 1)),
      model_(model),
      row_(row),
      removed_(model->exercise(row)) {}

void RemoveExerciseCommand::redo() {
    model_->remove_exercise(row_);
}
void RemoveExerciseCommand::undo() {
    model_->insert_exercise(row_, removed_);
}

MoveExerciseCommand::MoveExerciseCommand(ExerciseListModel* model, int from, int to)
    : QUndoCommand(QCoreApplication::translate("talus::ui::MoveExerciseCommand", "Move exercise %1 to %2")
                       .arg(from + 1)
                       .arg(to + 1)),
      model_(model),
      from_(from),
      to_(to) {}

void MoveExerciseCommand::redo() {
    model_->move_exercise(from_, to_);
}
void MoveExerciseCommand::undo() {
    model_->move_exercise(to_, from_);
}

EditExerciseCommand::EditExerciseCommand(ExerciseListModel* model, int row, sessions::Exercise before,
                                         sessions::Exercise after, QString field)
    : QUndoCommand(QCoreApplication::translate("talus::ui::EditExerciseCommand", "Change %1 of exercise %2")
                       .arg(field)
                       .arg(row + 1)),
      model_(model),
      row_(row),
      before_(std::move(before)),
      after_(std::move(after)),
      field_(std::move(field)) {}

void EditExerciseCommand::redo() {
    model_->replace_exercise(row_, after_);
}
void EditExerciseCommand::undo() {
    model_->replace_exercise(row_, before_);
}

bool EditExerciseCommand::mergeWith(const QUndoCommand* other) {
    const auto* edit = static_cast<const EditExerciseCommand*>(other);
    if (edit->row_ != row_ || edit->field_ != field_) {
        return false;
    }
    after_ = edit->after_;
    return true;
}

ReplacePlanCommand::ReplacePlanCommand(ExerciseListModel* model, sessions::SessionPlan after,
                                       const QString& text)
    : QUndoCommand(text), model_(model), before_(model->plan()), after_(std::move(after)) {}

void ReplacePlanCommand::redo() {
    model_->set_plan(after_);
}
void ReplacePlanCommand::undo() {
    model_->set_plan(before_);
}

}  // namespace talus::ui
