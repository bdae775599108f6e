#pragma once
// The plan being composed (a clinic::PlanDocument), seen as the list of its exercises. It follows every
// change of the document row by row, so that a list view keeps its selection and scroll position through
// an edit, an undo or a redo; it changes nothing itself.
#include <QAbstractListModel>

#include "talus/clinic/plan_change.hpp"
#include "talus/clinic/plan_document.hpp"
#include "talus/sessions/session_plan.hpp"

namespace talus::ui {

class ExerciseListModel : public QAbstractListModel {
    Q_OBJECT
  public:
    explicit ExerciseListModel(const clinic::PlanDocument& document, QObject* parent = nullptr);

    const sessions::SessionPlan& plan() const { return document_.plan(); }
    const sessions::Exercise& exercise(int row) const { return document_.exercise(row); }
    int exercise_count() const { return document_.exercise_count(); }

    /// The language changed: every row's summary is worded again (dataChanged), the plan is untouched.
    void retranslate();

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;

  signals:
    /// After every change, whatever it was, once the rows show it: what validation and the plots listen to.
    void plan_changed();

  private:
    void begin_change(const clinic::PlanChange& change);
    void end_change(const clinic::PlanChange& change);

    const clinic::PlanDocument& document_;
};

}  // namespace talus::ui
