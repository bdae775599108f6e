#pragma once
// The plan being composed, seen as the list of its exercises. It owns the SessionPlan; the composer's undo
// commands are the only code that changes it, so every change can be undone.
#include <QAbstractListModel>

#include "talus/sessions/session_plan.hpp"

namespace talus::ui {

class ExerciseListModel : public QAbstractListModel {
    Q_OBJECT
  public:
    explicit ExerciseListModel(QObject* parent = nullptr);

    const sessions::SessionPlan& plan() const { return plan_; }
    const sessions::Exercise& exercise(int row) const {
        return plan_.exercises.at(static_cast<std::size_t>(row));
    }
    int exercise_count() const { return static_cast<int>(plan_.exercises.size()); }

    void set_plan(sessions::SessionPlan plan);
    /// The language changed: every row's summary is worded again (dataChanged), the plan is untouched.
    void retranslate();
    void insert_exercise(int row, sessions::Exercise exercise);
    void remove_exercise(int row);
    /// Moves the exercise at `from` so that it ends up at index `to` (both in the list as it is before).
    void move_exercise(int from, int to);
    void replace_exercise(int row, sessions::Exercise exercise);

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

  signals:
    /// After every change, whatever it was: what validation and the plots listen to.
    void plan_changed();

  private:
    sessions::SessionPlan plan_;
};

}  // namespace talus::ui
