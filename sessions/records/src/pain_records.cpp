// SessionStore's pain records (pain_rating.hpp): each run's ratings, the Pain button's events and each
// patient's stop rule. Kept apart from session_store.cpp, in tables of their own (migration 6).
#include "statement.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

using detail::Statement;

void check_rating(const std::optional<int>& rating, std::string_view what) {
    if (rating) {
        if (const auto problem = pain_rating_problem(*rating, what)) {
            throw StoreError(*problem + "; nothing was written");
        }
    }
}

std::optional<int> optional_rating(const Statement& row, int column) {
    if (const auto value = row.optional_integer(column)) {
        return static_cast<int>(*value);
    }
    return std::nullopt;
}

std::optional<kinematics::Angles> optional_angles(const Statement& row, int first) {
    if (row.is_null(first)) {
        return std::nullopt;
    }
    return kinematics::Angles(row.real(first), row.real(first + 1), row.real(first + 2));
}

constexpr const char* kPainEventColumns =
    "id, run_id, t_s, commanded_abduction_deg, commanded_dorsiflexion_deg, commanded_eversion_deg, "
    "measured_abduction_deg, measured_dorsiflexion_deg, measured_eversion_deg, rating";

PainEvent read_pain_event(const Statement& row) {
    PainEvent event;
    event.id = row.integer(0);
    event.run_id = row.integer(1);
    event.t_s = row.real(2);
    event.commanded_deg = kinematics::Angles(row.real(3), row.real(4), row.real(5));
    event.measured_deg = optional_angles(row, 6);
    event.rating = optional_rating(row, 9);
    return event;
}

}  // namespace

void SessionStore::record_pain(std::int64_t patient_id, std::int64_t run_id, const PainRatings& ratings) {
    if (!ratings.before && !ratings.after) {
        throw StoreError("no pain rating given for run " + std::to_string(run_id) +
                         ": give the rating before the run, after it, or both");
    }
    check_rating(ratings.before, "pain before");
    check_rating(ratings.after, "pain after");
    const std::optional<RunRecord> found = run(run_id);
    if (!found) {
        throw StoreError("no run with id " + std::to_string(run_id) + "; nothing was written");
    }
    if (found->patient_id != patient_id) {
        const std::optional<Patient> asked = patient(patient_id);
        throw StoreError("run " + std::to_string(run_id) + " is patient " + found->patient_code + "'s, not " +
                         (asked ? asked->code : "patient id " + std::to_string(patient_id)) +
                         "'s; nothing was written");
    }
    Statement upsert(*db_,
                     "INSERT INTO run_pain (run_id, pain_before, pain_after) VALUES (?1, ?2, ?3) "
                     "ON CONFLICT (run_id) DO UPDATE SET pain_before = coalesce(?2, run_pain.pain_before), "
                     "pain_after = coalesce(?3, run_pain.pain_after)");
    upsert.bind(1, run_id).bind(2, ratings.before).bind(3, ratings.after);
    upsert.run();
}

PainRatings SessionStore::pain_ratings(std::int64_t run_id) const {
    Statement select(*db_, "SELECT pain_before, pain_after FROM run_pain WHERE run_id = ?1");
    select.bind(1, run_id);
    if (!select.step()) {
        return {};
    }
    return {optional_rating(select, 0), optional_rating(select, 1)};
}

PainEvent SessionStore::add_pain_event(std::int64_t run_id, const NewPainEvent& event) {
    if (!run(run_id)) {
        throw StoreError("no run with id " + std::to_string(run_id) + "; the pain event was not written");
    }
    Statement insert(
        *db_,
        "INSERT INTO pain_events (run_id, t_s, commanded_abduction_deg, commanded_dorsiflexion_deg, "
        "commanded_eversion_deg, measured_abduction_deg, measured_dorsiflexion_deg, "
        "measured_eversion_deg) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8) RETURNING id");
    insert.bind(1, run_id).bind(2, event.t_s);
    for (int i = 0; i < 3; ++i) {
        insert.bind(3 + i, event.commanded_deg[i]);
        if (event.measured_deg) {
            insert.bind(6 + i, (*event.measured_deg)[i]);
        } else {
            insert.bind_null(6 + i, detail::ValueType::kReal);
        }
    }
    insert.step();
    const std::int64_t id = insert.integer(0);
    insert.reset();
    Statement select(*db_, std::string("SELECT ") + kPainEventColumns + " FROM pain_events WHERE id = ?1");
    select.bind(1, id);
    select.step();
    return read_pain_event(select);
}

void SessionStore::rate_pain_event(std::int64_t pain_event_id, int rating) {
    check_rating(rating, "the pain rating");
    Statement update(*db_, "UPDATE pain_events SET rating = ?2 WHERE id = ?1");
    update.bind(1, pain_event_id).bind(2, rating);
    if (update.run() == 0) {
        throw StoreError("no pain event with id " + std::to_string(pain_event_id));
    }
}

std::vector<PainEvent> SessionStore::pain_events(std::int64_t run_id) const {
    Statement select(*db_, std::string("SELECT ") + kPainEventColumns +
                               " FROM pain_events WHERE run_id = ?1 ORDER BY t_s, id");
    select.bind(1, run_id);
    std::vector<PainEvent> events;
    while (select.step()) {
        events.push_back(read_pain_event(select));
    }
    return events;
}

void SessionStore::set_pain_stop_rule(std::int64_t patient_id, std::optional<int> stop_at) {
    if (stop_at) {
        if (const auto problem = pain_stop_rule_problem(*stop_at)) {
            throw StoreError(*problem + "; nothing was written");
        }
    }
    if (!patient(patient_id)) {
        throw StoreError("no patient with id " + std::to_string(patient_id));
    }
    if (!stop_at) {
        Statement remove(*db_, "DELETE FROM pain_stop_rules WHERE patient_id = ?1");
        remove.bind(1, patient_id);
        remove.run();
        return;
    }
    Statement upsert(*db_,
                     "INSERT INTO pain_stop_rules (patient_id, stop_at) VALUES (?1, ?2) "
                     "ON CONFLICT (patient_id) DO UPDATE SET stop_at = ?2");
    upsert.bind(1, patient_id).bind(2, *stop_at);
    upsert.run();
}

std::optional<int> SessionStore::pain_stop_rule(std::int64_t patient_id) const {
    Statement select(*db_, "SELECT stop_at FROM pain_stop_rules WHERE patient_id = ?1");
    select.bind(1, patient_id);
    return select.step() ? optional_rating(select, 0) : std::nullopt;
}

}  // namespace talus::sessions
