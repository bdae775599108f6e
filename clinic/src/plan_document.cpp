#include "talus/clinic/plan_document.hpp"

#include <exception>

#include <QFileInfo>
#include <QSaveFile>

#include "plan_file.hpp"
#include "talus/sessions/plan_json.hpp"

namespace talus::clinic {

namespace {

sessions::SessionPlan empty_plan() {
    sessions::SessionPlan plan;
    plan.name = "New plan";
    return plan;
}

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

}  // namespace

PlanDocument::PlanDocument(QObject* parent) : QObject(parent), plan_(empty_plan()) {
    qRegisterMetaType<talus::clinic::PlanChange>();
}

PlanDocument::~PlanDocument() = default;

void PlanDocument::insert_exercise(int row, sessions::Exercise exercise, const QString& text) {
    if (row < 0 || row > exercise_count()) {
        return;
    }
    push({text, Insert{row, std::move(exercise)}, Remove{row}, {}});
}

void PlanDocument::remove_exercise(int row, const QString& text) {
    if (row < 0 || row >= exercise_count()) {
        return;
    }
    push({text, Remove{row}, Insert{row, exercise(row)}, {}});
}

void PlanDocument::move_exercise(int from, int to, const QString& text) {
    if (from < 0 || from >= exercise_count() || to < 0 || to >= exercise_count() || from == to) {
        return;
    }
    push({text, Move{from, to}, Move{to, from}, {}});
}

void PlanDocument::edit_exercise(int row, sessions::Exercise exercise, const QString& field,
                                 const QString& text) {
    if (row < 0 || row >= exercise_count()) {
        return;
    }
    const QString key = QStringLiteral("%1/%2").arg(row).arg(field);
    push({text, ReplaceExercise{row, std::move(exercise)}, ReplaceExercise{row, this->exercise(row)}, key});
}

void PlanDocument::replace_plan(sessions::SessionPlan plan, const QString& text) {
    push({text, ReplacePlan{std::move(plan)}, ReplacePlan{plan_}, {}});
}

void PlanDocument::start_empty(const QString& text) {
    replace_plan(empty_plan(), text);
    file_path_.clear();
}

void PlanDocument::push(Step step) {
    const bool was_clean = is_clean();
    apply(step.redo);
    if (index_ < steps_.size()) {
        // What was undone cannot be redone after a new step; nor can the saved state be reached again.
        steps_.erase(steps_.begin() + static_cast<std::ptrdiff_t>(index_), steps_.end());
        if (clean_index_ && *clean_index_ > index_) {
            clean_index_.reset();
        }
    }
    const bool merges = index_ > 0 && !step.merge_key.isEmpty() &&
                        steps_[index_ - 1].merge_key == step.merge_key &&
                        !(clean_index_ && *clean_index_ == index_);
    if (merges) {
        steps_[index_ - 1].redo = std::move(step.redo);  // the first step's undo and name stay
    } else {
        steps_.push_back(std::move(step));
        ++index_;
    }
    report_undo_state(was_clean);
}

void PlanDocument::undo() {
    if (!can_undo()) {
        return;
    }
    const bool was_clean = is_clean();
    --index_;
    apply(steps_[index_].undo);
    report_undo_state(was_clean);
}

void PlanDocument::redo() {
    if (!can_redo()) {
        return;
    }
    const bool was_clean = is_clean();
    apply(steps_[index_].redo);
    ++index_;
    report_undo_state(was_clean);
}

QString PlanDocument::undo_text() const {
    return can_undo() ? steps_[index_ - 1].text : QString();
}

QString PlanDocument::redo_text() const {
    return can_redo() ? steps_[index_].text : QString();
}

void PlanDocument::mark_clean() {
    const bool was_clean = is_clean();
    clean_index_ = index_;
    report_undo_state(was_clean);
}

void PlanDocument::report_undo_state(bool was_clean) {
    if (is_clean() != was_clean) {
        emit clean_changed(is_clean());
    }
    emit undo_state_changed();
}

void PlanDocument::apply(const Operation& operation) {
    using Kind = PlanChange::Kind;
    auto& exercises = plan_.exercises;
    const auto at = [&exercises](int row) { return exercises.begin() + row; };
    std::visit(Overloaded{
                   [&](const Insert& insert) {
                       const PlanChange change{Kind::kInsert, insert.row, -1};
                       emit about_to_change(change);
                       exercises.insert(at(insert.row), insert.exercise);
                       emit changed(change);
                   },
                   [&](const Remove& remove) {
                       const PlanChange change{Kind::kRemove, remove.row, -1};
                       emit about_to_change(change);
                       exercises.erase(at(remove.row));
                       emit changed(change);
                   },
                   [&](const Move& move) {
                       const PlanChange change{Kind::kMove, move.from, move.to};
                       emit about_to_change(change);
                       sessions::Exercise moved = std::move(*at(move.from));
                       exercises.erase(at(move.from));
                       exercises.insert(at(move.to), std::move(moved));
                       emit changed(change);
                   },
                   [&](const ReplaceExercise& replace) {
                       const PlanChange change{Kind::kReplaceExercise, replace.row, -1};
                       emit about_to_change(change);
                       *at(replace.row) = replace.exercise;
                       emit changed(change);
                   },
                   [&](const ReplacePlan& replace) {
                       const PlanChange change{Kind::kReplacePlan, -1, -1};
                       emit about_to_change(change);
                       plan_ = replace.plan;
                       emit changed(change);
                   },
               },
               operation);
}

QString PlanDocument::open_file(const QString& path) {
    sessions::SessionPlan opened;
    try {
        opened = sessions::load_plan(path.toStdString());
    } catch (const std::exception& error) {
        return tr("%1 cannot be opened: %2").arg(path, QString::fromStdString(error.what()));
    }
    replace_plan(std::move(opened), tr("Open %1").arg(QFileInfo(path).fileName()));
    file_path_ = path;
    mark_clean();
    return {};
}

QString PlanDocument::save_file(const QString& chosen_path) {
    // Open lists plan files by their extension: a file saved without it would be hidden there.
    const QString path =
        QFileInfo(chosen_path).suffix().compare(QStringLiteral("json"), Qt::CaseInsensitive) == 0
            ? chosen_path
            : chosen_path + QStringLiteral(".json");
    try {
        sessions::check_plan(plan_);
    } catch (const std::exception& error) {
        return tr("The plan cannot be saved yet: %1").arg(QString::fromStdString(error.what()));
    }
    QSaveFile file(path);
    const QByteArray text = QByteArray::fromStdString(sessions::plan_to_json(plan_));
    if (!file.open(QIODevice::WriteOnly) || file.write(text) != text.size() || !file.commit()) {
        return tr("%1 cannot be written: %2").arg(path, file.errorString());
    }
    file_path_ = path;
    mark_clean();
    return {};
}

QString PlanDocument::start_from_template(const PlanTemplate& chosen,
                                          const std::optional<std::string>& patient_code) {
    // Read again: the list may be older than the file.
    QString text;
    if (const QString problem = read_plan_file(chosen.file, text); !problem.isEmpty()) {
        return problem;
    }
    sessions::SessionPlan plan;
    try {
        plan = sessions::parse_plan(text.toStdString());
    } catch (const std::exception& error) {
        return tr("The template %1 cannot be used: %2")
            .arg(chosen.file, QString::fromStdString(error.what()));
    }
    if (patient_code) {
        plan.patient_code = patient_code;
    }
    const QString name = QString::fromStdString(plan.name);
    replace_plan(std::move(plan), tr("Start from template %1").arg(name));
    file_path_.clear();
    return {};
}

QString PlanDocument::open_stored(const sessions::SessionStore& store, std::int64_t plan_id) {
    sessions::SessionPlan plan;
    QString name;
    try {
        const std::optional<sessions::StoredPlan> stored = store.plan(plan_id);
        if (!stored) {
            return tr("Plan %1 is not in the database.").arg(plan_id);
        }
        // As it was saved, so that a plan saved before the text rules opens; saving it again checks them.
        plan = sessions::parse_plan(stored->plan_json, sessions::PlanText::kAsRecorded);
        name = QString::fromStdString(stored->name);
    } catch (const std::exception& error) {
        return tr("The stored plan cannot be opened: %1").arg(QString::fromStdString(error.what()));
    }
    replace_plan(std::move(plan), tr("Open %1").arg(name));
    file_path_.clear();
    mark_clean();  // as it is in the database
    return {};
}

std::variant<sessions::StoredPlan, QString> PlanDocument::save_to_store(sessions::SessionStore& store,
                                                                        const sessions::Patient& patient) {
    sessions::SessionPlan plan = plan_;
    plan.patient_code = patient.code;
    try {
        sessions::check_plan(plan);
        sessions::StoredPlan saved = store.save_plan(plan, patient.id);
        mark_clean();  // what is on screen is what the patient's entry holds
        return saved;
    } catch (const std::exception& error) {
        return tr("The plan was not saved: %1").arg(QString::fromStdString(error.what()));
    }
}

}  // namespace talus::clinic
