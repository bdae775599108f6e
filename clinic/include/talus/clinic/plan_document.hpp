#pragma once
// The plan being composed: the plan itself, every change to it as an undoable step, the file it was opened
// from or saved to and whether it changed since, and the ways in (a template, a file, the store) and out (a
// file, the store). The composer shows it and edits it; nothing else changes it.
//
// Undo is a small command stack of its own rather than QUndoStack, which Qt 6 keeps in QtGui: this library
// stays Qt Core. A plan is a value, so each step keeps what it did and what undoes it. It behaves as
// QUndoStack does where the console relies on it: a new step drops the steps that were undone, consecutive
// edits of the same field of the same exercise merge into one step (a spin box stepping) unless the plan was
// saved in between, and the document is clean at the step it was last saved or opened at.
#include <cstdint>
#include <optional>
#include <variant>
#include <vector>

#include <QObject>
#include <QString>

#include "talus/clinic/plan_change.hpp"
#include "talus/clinic/plan_template.hpp"
#include "talus/sessions/patient.hpp"
#include "talus/sessions/session_plan.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::clinic {

class PlanDocument : public QObject {
    Q_OBJECT
  public:
    /// Starts on an empty plan named "New plan", clean, with no file and nothing to undo.
    explicit PlanDocument(QObject* parent = nullptr);
    ~PlanDocument() override;

    const sessions::SessionPlan& plan() const { return plan_; }
    int exercise_count() const { return static_cast<int>(plan_.exercises.size()); }
    const sessions::Exercise& exercise(int row) const {
        return plan_.exercises.at(static_cast<std::size_t>(row));
    }

    // Edits. Each is one undoable step named `text` (worded by the caller, in its language); a row out of
    // range changes nothing.
    void insert_exercise(int row, sessions::Exercise exercise, const QString& text);
    void remove_exercise(int row, const QString& text);
    /// The exercise at `from` ends up at index `to` (both in the list as it is before).
    void move_exercise(int from, int to, const QString& text);
    /// `field` names what changed ("to_deg", "repetitions", ...): edits of the same field of the same
    /// exercise, one after the other, are one step.
    void edit_exercise(int row, sessions::Exercise exercise, const QString& field, const QString& text);
    /// The whole plan at once: its settings, a suggested fix. The file stays the plan's.
    void replace_plan(sessions::SessionPlan plan, const QString& text);
    /// An empty plan named "New plan", with no file, as one undoable step.
    void start_empty(const QString& text);

    bool can_undo() const { return index_ > 0; }
    bool can_redo() const { return index_ < steps_.size(); }
    void undo();
    void redo();
    /// The name of the step undo() (redo()) would take back (do again); empty when there is none.
    QString undo_text() const;
    QString redo_text() const;
    /// How many steps are kept, and how many of them are done (the rest were undone).
    int step_count() const { return static_cast<int>(steps_.size()); }
    int step_index() const { return static_cast<int>(index_); }
    /// True at the step the plan was last opened or saved at (and at the start).
    bool is_clean() const { return clean_index_ && *clean_index_ == index_; }
    void mark_clean();

    /// The file the plan was opened from or last saved to; empty for a plan that has none.
    const QString& file_path() const { return file_path_; }

    /// Each returns why it did not happen (naming the file, the field, the plan), or an empty string; the
    /// plan stays as it was when it did not.
    /// Opens a plan file as one undoable step; the document is then clean, with that file.
    QString open_file(const QString& path);
    /// Writes the plan (checked first) through a QSaveFile: the old file stays whole until the new one is.
    /// A path that does not end in ".json" gets it (file_path() then says where the plan went).
    QString save_file(const QString& path);
    /// The template's plan, for `patient_code` when one is given, as one undoable step with no file.
    QString start_from_template(const PlanTemplate& chosen, const std::optional<std::string>& patient_code);
    /// A plan saved in the store, as one undoable step with no file; the document is then clean.
    QString open_stored(const sessions::SessionStore& store, std::int64_t plan_id);
    /// Saves the plan in the store for `patient` (with the patient's code in it), replacing the patient's
    /// plan of the same name; the plan on screen keeps its file and its undo history, and is then clean.
    /// The stored plan, or why it was not saved.
    std::variant<sessions::StoredPlan, QString> save_to_store(sessions::SessionStore& store,
                                                              const sessions::Patient& patient);

  signals:
    /// Around every change of the plan (an edit, an undo, a redo), with what it does.
    void about_to_change(const talus::clinic::PlanChange& change);
    void changed(const talus::clinic::PlanChange& change);
    /// What can be undone or redone changed (or its name did).
    void undo_state_changed();
    void clean_changed(bool clean);

  private:
    struct Insert {
        int row;
        sessions::Exercise exercise;
    };
    struct Remove {
        int row;
    };
    struct Move {
        int from;
        int to;
    };
    struct ReplaceExercise {
        int row;
        sessions::Exercise exercise;
    };
    struct ReplacePlan {
        sessions::SessionPlan plan;
    };
    using Operation = std::variant<Insert, Remove, Move, ReplaceExercise, ReplacePlan>;
    struct Step {
        QString text;
        Operation redo;
        Operation undo;
        /// Steps with the same key, one after the other, merge; empty: never.
        QString merge_key;
    };

    void push(Step step);
    void apply(const Operation& operation);
    /// Emits clean_changed when is_clean() differs from `was_clean`, and undo_state_changed.
    void report_undo_state(bool was_clean);

    sessions::SessionPlan plan_;
    std::vector<Step> steps_;
    std::size_t index_ = 0;
    /// The step index the plan was saved at; empty when that state was undone and replaced.
    std::optional<std::size_t> clean_index_ = 0;
    QString file_path_;
};

}  // namespace talus::clinic
