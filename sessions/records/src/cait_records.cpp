// SessionStore's CAIT questionnaires (cait.hpp, cait_record.hpp), in a table of their own (migration 6).
#include "statement.hpp"
#include "stored_text.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

using detail::Statement;

constexpr const char* kCaitColumns =
    "id, patient_id, assessed_at, side, item1, item2, item3, item4, item5, item6, item7, item8, item9, "
    "score, "
    "notes";

CaitRecord read_cait(const Statement& row) {
    CaitRecord record;
    record.id = row.integer(0);
    record.patient_id = row.integer(1);
    record.assessed_at = row.text(2);
    record.side = side_from_name(row.text(3)).value_or(Side::kRight);  // the CHECK allows no other
    for (std::size_t i = 0; i < kCaitItemCount; ++i) {
        record.answers.option_index[i] = static_cast<int>(row.integer(4 + static_cast<int>(i)));
    }
    record.score = static_cast<int>(row.integer(13));
    record.notes = row.text(14);
    return record;
}

}  // namespace

CaitRecord SessionStore::add_cait(std::int64_t patient_id, const NewCaitRecord& record) {
    if (const auto problem = cait_answers_problem(record.answers)) {
        throw StoreError("CAIT answers: " + *problem + "; nothing was written");
    }
    detail::check_stored_text("CAIT notes", record.notes, detail::TextKind::kMultiline, kNotesMaxCharacters);
    detail::check_stored_text("CAIT date", record.assessed_at, detail::TextKind::kLine, 64);
    if (!patient(patient_id)) {
        throw StoreError("no patient with id " + std::to_string(patient_id));
    }
    Statement insert(
        *db_,
        "INSERT INTO cait_assessments (patient_id, assessed_at, side, item1, item2, item3, item4, "
        "item5, item6, item7, item8, item9, score, notes) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, "
        "?9, ?10, ?11, ?12, ?13, ?14) RETURNING id");
    insert.bind(1, patient_id)
        .bind(2, record.assessed_at.empty() ? utc_now_iso8601() : record.assessed_at)
        .bind(3, side_name(record.side));
    for (std::size_t i = 0; i < kCaitItemCount; ++i) {
        insert.bind(4 + static_cast<int>(i), record.answers.option_index[i]);
    }
    insert.bind(13, cait_score(record.answers)).bind(14, record.notes);
    insert.step();
    const std::int64_t id = insert.integer(0);
    insert.reset();
    Statement select(*db_, std::string("SELECT ") + kCaitColumns + " FROM cait_assessments WHERE id = ?1");
    select.bind(1, id);
    select.step();
    return read_cait(select);
}

std::vector<CaitRecord> SessionStore::cait_records(std::int64_t patient_id) const {
    Statement select(*db_, std::string("SELECT ") + kCaitColumns +
                               " FROM cait_assessments WHERE patient_id = ?1 ORDER BY assessed_at, id");
    select.bind(1, patient_id);
    std::vector<CaitRecord> records;
    while (select.step()) {
        records.push_back(read_cait(select));
    }
    return records;
}

}  // namespace talus::sessions
