#pragma once
// What one change to a plan document did, so that a list of its exercises can follow it row by row
// (inserted, removed, moved, edited) instead of starting over after every edit.
#include <QMetaType>

namespace talus::clinic {

struct PlanChange {
    enum class Kind {
        kInsert,           // an exercise was inserted at `row`
        kRemove,           // the exercise at `row` was removed
        kMove,             // the exercise at `row` now stands at index `to` (both counted before the move)
        kReplaceExercise,  // the exercise at `row` was changed
        kReplacePlan,      // anything else: the whole plan (its settings, a template, a file)
    };
    Kind kind = Kind::kReplacePlan;
    int row = -1;
    int to = -1;
};

}  // namespace talus::clinic

Q_DECLARE_METATYPE(talus::clinic::PlanChange)
