#pragma once
// Every change the composer makes to a plan, as an undoable command on the ExerciseListModel. Consecutive
// edits of the same field of the same exercise (a spin box stepping) merge into one undo step.
#include <QUndoCommand>

#include "talus/sessions/session_plan.hpp"

namespace talus::ui {

class ExerciseListModel;

class AddExerciseCommand : public QUndoCommand {
  public:
    AddExerciseCommand(ExerciseListModel* model, int row, sessions::Exercise exercise, const QString& text);
    void redo() override;
    void undo() override;

  private:
    ExerciseListModel* model_;
    int row_;
    sessions::Exercise exercise_;
};

class RemoveExerciseCommand : public QUndoCommand {
  public:
    RemoveExerciseCommand(ExerciseListModel* model, int row);
    void redo() override;
    void undo() override;

  private:
    ExerciseListModel* model_;
    int row_;
    sessions::Exercise removed_;
};

class MoveExerciseCommand : public QUndoCommand {
  public:
    MoveExerciseCommand(ExerciseListModel* model, int from, int to);
    void redo() override;
    void undo() override;

  private:
    ExerciseListModel* model_;
    int from_;
    int to_;
};

class EditExerciseCommand : public QUndoCommand {
  public:
    /// `field` names what changed ("to_deg", "repetitions", ...): edits of the same field merge.
    EditExerciseCommand(ExerciseListModel* model, int row, sessions::Exercise before,
                        sessions::Exercise after, QString field);
    void redo() override;
    void undo() override;
    int id() const override { return kId; }
    bool mergeWith(const QUndoCommand* other) override;

  private:
    static constexpr int kId = 0x7a1e;
    ExerciseListModel* model_;
    int row_;
    sessions::Exercise before_;
    sessions::Exercise after_;
    QString field_;
};

/// The whole plan at once: its settings (name, rate, warm-up, notes), a suggested fix, a template.
class ReplacePlanCommand : public QUndoCommand {
  public:
    ReplacePlanCommand(ExerciseListModel* model, sessions::SessionPlan after, const QString& text);
    void redo() override;
    void undo() override;

  private:
    ExerciseListModel* model_;
    sessions::SessionPlan before_;
    sessions::SessionPlan after_;
};

}  // namespace talus::ui
