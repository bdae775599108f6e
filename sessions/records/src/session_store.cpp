#include "talus/sessions/session_store.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <system_error>

#include <nlohmann/json.hpp>

#include "case_folding.hpp"
#include "event_args_json.hpp"
#include "postgres_connection.hpp"
#include "private_files.hpp"
#include "schema.hpp"
#include "schema_postgres.hpp"
#include "sqlite_connection.hpp"
#include "statement.hpp"
#include "stored_text.hpp"
#include "talus/sessions/plan_json.hpp"
#include "utf8_text.hpp"

namespace talus::sessions {

static_assert(detail::kMigrations.size() == kSchemaVersion, "one migration per schema version");

namespace {

using detail::Statement;

/// Binds the three device columns from `first` on; left unbound (NULL) when the device said nothing. What a
/// device says is recorded whatever bytes it holds: text that is not UTF-8 is kept with U+FFFD in its place.
void bind_device_report(Statement& statement, int first, const std::optional<DeviceReport>& report) {
    if (report) {
        statement.bind(first, report->device_time_s)
            .bind(first + 1, detail::with_replacement_characters(report->state))
            .bind(first + 2, static_cast<std::int64_t>(report->fault_bits));
    }
}

/// The advisory lock one PostgreSQL store holds while it reads the schema version and migrates.
constexpr std::int64_t kMigrationLockKey = 0x74616c76;

/// Samples per COPY statement on a server: about a tenth of a second's work for it (117,000 samples/s over
/// loopback, docs/benchmarks.md), far within a run log's 2 s statement deadline.
constexpr std::size_t kSamplesPerCopy = 10000;

constexpr const char* kPatientColumns =
    "id, code, name, birth_year, sport, injured_side, notes, created_at, ankle_axis_height_m";

/// A text column of a patient, noting in repaired_fields when it was not UTF-8 in the file.
std::string patient_text(const Statement& row, int column, const char* field, Patient& patient) {
    if (row.text_was_repaired(column)) {
        patient.repaired_fields.emplace_back(field);
    }
    return row.text(column);
}

Patient read_patient(const Statement& row) {
    Patient patient;
    patient.id = row.integer(0);
    patient.code = patient_text(row, 1, "code", patient);
    patient.name = patient_text(row, 2, "name", patient);
    if (const auto year = row.optional_integer(3)) {
        patient.birth_year = static_cast<int>(*year);
    }
    patient.sport = patient_text(row, 4, "sport", patient);
    if (const auto side = row.optional_text(5)) {
        patient.injured_side = side_from_name(*side);
    }
    patient.notes = patient_text(row, 6, "notes", patient);
    patient.created_at = row.text(7);
    patient.ankle_axis_height_m = row.optional_real(8);
    return patient;
}

/// The code as it is stored: trimmed and checked; throws StoreError naming what is wrong.
std::string checked_patient_code(std::string_view code) {
    const std::string trimmed = trimmed_patient_code(code);
    if (trimmed.empty()) {
        throw StoreError("a patient needs a code");
    }
    if (const auto problem = patient_code_problem(trimmed)) {
        throw StoreError("patient code " + detail::printable_quote(trimmed) + " " + *problem +
                         "; nothing was written");
    }
    return trimmed;
}

void check_ankle_axis_height(const std::optional<double>& height_m) {
    if (height_m) {
        if (const auto problem = ankle_axis_height_problem(*height_m)) {
            throw StoreError("the ankle axis height " + *problem + "; nothing was written");
        }
    }
}

void check_patient_text(const std::string& name, const std::string& sport, const std::string& notes) {
    detail::check_stored_text("patient name", name, detail::TextKind::kLine, kPatientNameMaxCharacters);
    detail::check_stored_text("patient sport", sport, detail::TextKind::kLine, kPatientSportMaxCharacters);
    detail::check_stored_text("patient notes", notes, detail::TextKind::kMultiline, kNotesMaxCharacters);
}

constexpr const char* kAssessmentColumns =
    "id, patient_id, assessed_at, abduction_min_deg, abduction_max_deg, dorsiflexion_min_deg, "
    "dorsiflexion_max_deg, eversion_min_deg, eversion_max_deg, notes, "
    "(SELECT u.name FROM users u WHERE u.id = rom_assessments.user_id), source, jog_speed_deg_s, jog_run_id";

RomAssessment read_assessment(const Statement& row) {
    RomAssessment assessment;
    assessment.id = row.integer(0);
    assessment.patient_id = row.integer(1);
    assessment.assessed_at = row.text(2);
    assessment.pain_free.abduction = {row.real(3), row.real(4)};
    assessment.pain_free.dorsiflexion = {row.real(5), row.real(6)};
    assessment.pain_free.eversion = {row.real(7), row.real(8)};
    assessment.notes = row.text(9);
    assessment.assessed_by = row.optional_text(10);
    assessment.origin.source = assessment_source_from_name(row.text(11)).value_or(AssessmentSource::kManual);
    assessment.origin.jog_speed_deg_s = row.optional_real(12);
    assessment.origin.jog_run_id = row.optional_integer(13);
    return assessment;
}

constexpr const char* kRunSelect =
    "SELECT r.id, r.patient_id, p.code, r.plan_id, r.plan_name, r.plan_json, r.profile_json, r.device, "
    "r.started_at, r.ended_at, r.outcome, (SELECT count(*) FROM samples s WHERE s.run_id = r.id), "
    "r.foot_side, (SELECT u.name FROM users u WHERE u.id = r.user_id), r.kind "
    "FROM runs r JOIN patients p ON p.id = r.patient_id ";

RunRecord read_run(const Statement& row) {
    RunRecord run;
    run.id = row.integer(0);
    run.patient_id = row.integer(1);
    run.patient_code = row.text(2);
    run.plan_id = row.optional_integer(3);
    run.plan_name = row.text(4);
    run.plan_json = row.text(5);
    run.profile_json = row.text(6);
    run.device = row.text(7);
    run.started_at = row.text(8);
    run.ended_at = row.optional_text(9);
    if (const auto outcome = row.optional_text(10)) {
        run.outcome = outcome_from_name(*outcome);
    }
    run.sample_count = row.integer(11);
    if (const auto side = row.optional_text(12)) {
        run.side = side_from_name(*side);
    }
    run.user_name = row.optional_text(13);
    run.kind = run_kind_from_name(row.text(14)).value_or(RunKind::kPlan);
    return run;
}

constexpr const char* kPlanColumns =
    "id, patient_id, name, plan_json, created_at, (SELECT u.name FROM users u WHERE u.id = plans.user_id)";

StoredPlan read_plan(const Statement& row) {
    return {row.integer(0), row.optional_integer(1), row.text(2), row.text(3),
            row.text(4),    row.optional_text(5)};
}

constexpr const char* kUserColumns =
    "id, name, role, password_hash, created_at, failed_logins, last_failure_at, disabled_at";

UserAccount read_user(const Statement& row) {
    UserAccount user;
    user.id = row.integer(0);
    user.name = row.text(1);
    user.role = role_from_name(row.text(2)).value_or(UserRole::kTherapist);
    user.password_hash = row.raw_text(3);
    user.created_at = row.text(4);
    user.failed_logins = static_cast<int>(row.integer(5));
    user.last_failure_at = row.optional_text(6);
    user.disabled_at = row.optional_text(7);
    return user;
}

/// The name as stored: no surrounding space, one line, at most kUserNameMaxCharacters.
void check_user_name(const std::string& name) {
    if (name.empty()) {
        throw StoreError("a user needs a name");
    }
    if (name.front() == ' ' || name.back() == ' ') {
        throw StoreError("user name " + detail::printable_quote(name) +
                         " starts or ends with a space; nothing was written");
    }
    detail::check_stored_text("user name", name, detail::TextKind::kLine, kUserNameMaxCharacters);
}

std::string range_text(const kinematics::RangeOfMotion& range) {
    std::string text;
    const char* axes[] = {"abduction", "dorsiflexion", "eversion"};
    for (int axis = 0; axis < 3; ++axis) {
        char part[96];
        std::snprintf(part, sizeof part, "%s%s %.1f..%.1f deg", axis == 0 ? "" : ", ", axes[axis],
                      range.axis(axis).min_deg, range.axis(axis).max_deg);
        text += part;
    }
    return text;
}

std::string plan_name_of(const std::string& plan_json) {
    try {
        const auto document = nlohmann::json::parse(plan_json);
        if (document.is_object() && document.contains("name") && document["name"].is_string()) {
            return document["name"].get<std::string>();
        }
    } catch (const nlohmann::json::exception&) {
    }
    throw StoreError("the run's plan is not a plan file (no name): a run must freeze a copy of its plan");
}

bool is_unique_violation(const detail::Connection& db) {
    return db.last_failure() == detail::FailureKind::kUniqueViolation;
}

/// Which patient already holds a code (exactly, or but for case), for the message that refuses it.
std::string code_taken_message(detail::Connection& db, const std::string& code) {
    Statement select(db,
                     "SELECT code FROM patients WHERE code = ?1 OR code_key = ?2 ORDER BY code = ?1 DESC");
    select.bind(1, code).bind(2, patient_code_key(code));
    if (select.step() && select.raw_text(0) != code) {
        return "patient code " + detail::printable_quote(code) + " already exists as " +
               detail::printable_quote(select.raw_text(0)) + " (codes are unique regardless of case)";
    }
    return "patient code '" + code + "' already exists";
}

/// Pages up to which the open check reads the whole file (64 MiB, about 360 000 samples): a full quick_check
/// costs about 18 us of CPU per page (a log of 1M samples written by the SampleWriter, 45 058 pages: 0.83 s
/// of CPU, 2.0 s wall on the loaded 2-core VM; 250 000 samples: 0.2 s CPU, 0.5 s wall), so a larger file is
/// checked table by table without its samples (14 ms for the 1M-sample file), and the samples wait for
/// talus-cli db check.
constexpr std::int64_t kFullOpenCheckPages = 16384;

/// A check pragma's findings, one per line, without "ok" and the "*** in database main ***" heading; an error
/// that stops the check (SQLITE_CORRUPT) is a finding too.
std::vector<std::string> pragma_findings(detail::SqliteConnection& db, const std::string& pragma) {
    std::vector<std::string> findings;
    try {
        Statement check(db, pragma);
        while (check.step()) {
            const std::string row = check.text(0);
            std::size_t start = 0;
            while (start <= row.size()) {
                const std::size_t end = std::min(row.find('\n', start), row.size());
                std::string line = row.substr(start, end - start);
                if (!line.empty() && line != "ok" && line != "*** in database main ***") {
                    findings.push_back(std::move(line));
                }
                start = end + 1;
            }
        }
    } catch (const DamagedDatabaseError&) {
        findings.push_back(std::string(sqlite3_errmsg(db.handle())));
    }
    return findings;
}

/// PRAGMA quick_check, bounded as kFullOpenCheckPages says.
std::vector<std::string> open_check_findings(detail::SqliteConnection& db) {
    Statement pages(db, "PRAGMA page_count");
    const std::int64_t page_count = pages.step() ? pages.integer(0) : 0;
    if (page_count <= kFullOpenCheckPages) {
        return pragma_findings(db, "PRAGMA quick_check(10)");
    }
    std::vector<std::string> findings;
    Statement tables(db, "SELECT name FROM sqlite_schema WHERE type = 'table' AND name <> 'samples'");
    while (tables.step()) {
        for (std::string& finding : pragma_findings(db, "PRAGMA quick_check('" + tables.raw_text(0) + "')")) {
            findings.push_back(std::move(finding));
        }
    }
    return findings;
}

std::string joined(const std::vector<std::string>& lines, std::size_t at_most) {
    std::string out;
    for (std::size_t i = 0; i < lines.size() && i < at_most; ++i) {
        out += (i == 0 ? "" : "; ") + lines[i];
    }
    if (lines.size() > at_most) {
        out += "; and " + std::to_string(lines.size() - at_most) + " more";
    }
    return out;
}

}  // namespace

std::string utc_now_iso8601() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

SessionStore::SessionStore(const StoreLocation& location, OpenCheck check, StoreDeadlines deadlines)
    : location_(location), deadlines_(deadlines) {
    if (location_.is_file()) {
        open_sqlite(check);
    } else {
        open_postgres();
    }
}

detail::SqliteConnection& SessionStore::sqlite() const {
    if (backend() != StoreBackend::kSqlite) {
        throw StoreError(location_.display() + ": this is SQLite's alone, and the database is PostgreSQL");
    }
    return static_cast<detail::SqliteConnection&>(*db_);
}

void SessionStore::open_sqlite(OpenCheck check) {
    const std::filesystem::path& file = location_.file();
    try {
        if (file.has_parent_path()) {
            detail::create_private_directories(file.parent_path());
        }
        notices_ = detail::make_database_files_private(file);
    } catch (const StoreError& error) {
        throw StoreError(file.string() + ": " + error.what());
    }
    // No SQLITE_OPEN_CREATE: the file exists now, made private above, and SQLite's -wal and -shm copy its
    // permissions.
    sqlite3* handle = nullptr;
    if (sqlite3_open_v2(file.c_str(), &handle, SQLITE_OPEN_READWRITE, nullptr) != SQLITE_OK) {
        const std::string reason = handle != nullptr ? sqlite3_errmsg(handle) : "out of memory";
        sqlite3_close(handle);
        throw StoreError(file.string() + ": cannot be opened: " + reason);
    }
    db_ = std::make_unique<detail::SqliteConnection>(handle, deadlines_.lock);
    try {
        detail::execute(*db_, "PRAGMA foreign_keys = ON");
        // Everything up to the migrations only reads: a file that is refused is left exactly as it was.
        const int version = read_known_version();
        if (check == OpenCheck::kQuick) {
            if (const auto findings = open_check_findings(sqlite()); !findings.empty()) {
                throw DamagedDatabaseError(
                    detail::damaged_message(file.string(), "PRAGMA quick_check: " + joined(findings, 3)));
            }
        }
        {
            Statement journal(*db_, "PRAGMA journal_mode = WAL");
            journal.step();
        }
        // WAL with synchronous NORMAL survives a killed process intact; only a power cut can lose the last
        // commits.
        detail::execute(*db_, "PRAGMA synchronous = NORMAL");
        migrate(version);
    } catch (const DamagedDatabaseError&) {
        db_.reset();
        throw;
    } catch (const StoreError& error) {
        db_.reset();
        throw StoreError(file.string() + ": " + error.what());
    }
}

void SessionStore::open_postgres() {
    const std::string shown = location_.display();
    db_ = std::make_unique<detail::PostgresConnection>(location_.connection_uri(), shown, deadlines_);
    try {
        // One store migrates at a time: a second console opening the same new database waits, then finds it
        // migrated. A session-level advisory lock, since the migrations take transactions of their own.
        detail::execute(*db_, "SELECT pg_advisory_lock(" + std::to_string(kMigrationLockKey) + ")");
        try {
            detail::execute(*db_, "CREATE TABLE IF NOT EXISTS talus_schema (version INTEGER NOT NULL)");
            migrate(read_known_version());
        } catch (...) {
            db_->rollback();
            detail::execute(*db_, "SELECT pg_advisory_unlock(" + std::to_string(kMigrationLockKey) + ")");
            throw;
        }
        detail::execute(*db_, "SELECT pg_advisory_unlock(" + std::to_string(kMigrationLockKey) + ")");
    } catch (const StoreError& error) {
        db_.reset();
        throw StoreError(shown + ": " + error.what());
    }
}

int SessionStore::read_known_version() const {
    int version = 0;
    try {
        version = schema_version();  // the first read of the file: junk fails here
    } catch (const DamagedDatabaseError&) {
        throw DamagedDatabaseError(file().string() +
                                   " is not a talus database: it is not an SQLite file, or its first page is "
                                   "damaged; nothing was changed. Check it with: talus-cli db check --db " +
                                   file().string());
    }
    if (version < 0 || version > kSchemaVersion) {
        throw StoreError(
            "schema version " + std::to_string(version) +
            (version < 0 ? " is not one talus ever writes (the file may be damaged or from another program)"
                         : " is newer than this program's " + std::to_string(kSchemaVersion) +
                               "; use a newer talus") +
            "; nothing was changed");
    }
    if (version == 0) {
        Statement tables(*db_, backend() == StoreBackend::kSqlite
                                   ? "SELECT count(*) FROM sqlite_schema"
                                   : "SELECT count(*) FROM pg_tables WHERE schemaname = current_schema() "
                                     "AND tablename <> 'talus_schema'");
        if (tables.step() && tables.integer(0) > 0) {
            throw StoreError(backend() == StoreBackend::kSqlite
                                 ? "is an SQLite database but not a talus one (it has tables and no talus "
                                   "schema version); nothing was changed"
                                 : "is a PostgreSQL database (schema) with tables but not a talus one (no "
                                   "talus schema version); nothing was changed");
        }
    }
    return version;
}

SessionStore::~SessionStore() = default;
SessionStore::SessionStore(SessionStore&&) noexcept = default;
SessionStore& SessionStore::operator=(SessionStore&&) noexcept = default;

void SessionStore::migrate(int version) {
    // read_known_version() made sure that 0 <= version <= kSchemaVersion.
    const auto& migrations =
        backend() == StoreBackend::kSqlite ? detail::kMigrations : detail::kPostgresMigrations;
    for (int next = version; next < kSchemaVersion; ++next) {
        const detail::Migration& migration = migrations[static_cast<std::size_t>(next)];
        detail::Transaction transaction(*db_);
        detail::execute(*db_, std::string(migration.sql));
        if (migration.program_step != nullptr) {
            migration.program_step(*db_, notices_);
        }
        write_schema_version(next + 1);
        transaction.commit();
    }
}

void SessionStore::write_schema_version(int version) {
    if (backend() == StoreBackend::kSqlite) {
        detail::execute(*db_, "PRAGMA user_version = " + std::to_string(version));
        return;
    }
    detail::execute(*db_, "DELETE FROM talus_schema");
    Statement insert(*db_, "INSERT INTO talus_schema (version) VALUES (?1)");
    insert.bind(1, version);
    insert.run();
}

void SessionStore::set_wait_hook(std::function<void()> hook) {
    db_->set_wait_hook(std::move(hook));
}

void SessionStore::set_max_page_count(std::int64_t pages) {
    Statement limit(sqlite(), "PRAGMA max_page_count = " + std::to_string(pages));
    limit.step();
}

int SessionStore::schema_version() const {
    Statement statement(*db_, backend() == StoreBackend::kSqlite ? "PRAGMA user_version"
                                                                 : "SELECT max(version) FROM talus_schema");
    return statement.step() ? static_cast<int>(statement.integer(0)) : 0;
}

std::string SessionStore::integrity_check() const {
    if (backend() != StoreBackend::kSqlite) {
        return "ok";
    }
    Statement statement(*db_, "PRAGMA integrity_check");
    std::string result;
    while (statement.step()) {
        result += (result.empty() ? "" : "\n") + statement.text(0);
    }
    return result;
}

Patient SessionStore::add_patient(const NewPatient& patient) {
    const std::string code = checked_patient_code(patient.code);
    check_patient_text(patient.name, patient.sport, patient.notes);
    check_ankle_axis_height(patient.ankle_axis_height_m);
    Statement insert(
        *db_,
        "INSERT INTO patients (code, code_key, name, birth_year, sport, injured_side, notes, "
        "created_at, ankle_axis_height_m) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9) RETURNING id");
    insert.bind(1, code).bind(2, patient_code_key(code)).bind(3, patient.name).bind(4, patient.birth_year);
    insert.bind(5, patient.sport);
    if (patient.injured_side) {
        insert.bind(6, side_name(*patient.injured_side));
    } else {
        insert.bind_null(6);
    }
    insert.bind(7, patient.notes).bind(8, utc_now_iso8601()).bind(9, patient.ankle_axis_height_m);
    detail::Transaction transaction(*db_);
    std::int64_t id = 0;
    try {
        insert.step();
        id = insert.integer(0);
        insert.reset();
    } catch (const StoreError&) {
        if (is_unique_violation(*db_)) {
            transaction.rollback();
            throw StoreError(code_taken_message(*db_, code));
        }
        throw;
    }
    audit_change({"patient_added", code, ""});
    transaction.commit();
    return *this->patient(id);
}

void SessionStore::update_patient(const Patient& patient) {
    const std::string code = checked_patient_code(patient.code);
    check_patient_text(patient.name, patient.sport, patient.notes);
    check_ankle_axis_height(patient.ankle_axis_height_m);
    // A code kept as it was keeps its key: two old codes that differ only in case (see schema.hpp) stay
    // editable.
    Statement update(
        *db_,
        "UPDATE patients SET code = ?2, code_key = CASE WHEN code = ?2 THEN code_key ELSE ?8 END, name = ?3, "
        "birth_year = ?4, sport = ?5, injured_side = ?6, notes = ?7, ankle_axis_height_m = ?9 WHERE id = ?1");
    update.bind(1, patient.id).bind(2, code).bind(3, patient.name).bind(4, patient.birth_year);
    update.bind(5, patient.sport);
    if (patient.injured_side) {
        update.bind(6, side_name(*patient.injured_side));
    } else {
        update.bind_null(6);
    }
    update.bind(7, patient.notes).bind(8, patient_code_key(code)).bind(9, patient.ankle_axis_height_m);
    detail::Transaction transaction(*db_);
    const std::optional<Patient> before = this->patient(patient.id);
    std::int64_t changed = 0;
    try {
        changed = update.run();
    } catch (const StoreError&) {
        if (is_unique_violation(*db_)) {
            transaction.rollback();
            throw StoreError(code_taken_message(*db_, code));
        }
        throw;
    }
    if (changed == 0) {
        throw StoreError("no patient with id " + std::to_string(patient.id));
    }
    audit_change({"patient_changed", code,
                  before && before->code != code ? "code was " + before->code : std::string()});
    transaction.commit();
}

std::vector<Patient> SessionStore::patients() const {
    Statement select(*db_, std::string("SELECT ") + kPatientColumns + " FROM patients ORDER BY code");
    std::vector<Patient> result;
    while (select.step()) {
        result.push_back(read_patient(select));
    }
    return result;
}

std::optional<Patient> SessionStore::patient(std::int64_t id) const {
    Statement select(*db_, std::string("SELECT ") + kPatientColumns + " FROM patients WHERE id = ?1");
    select.bind(1, id);
    return select.step() ? std::optional(read_patient(select)) : std::nullopt;
}

std::optional<Patient> SessionStore::patient_by_code(const std::string& code) const {
    // The exact code first (two old codes may differ only in case), then the same code in any case.
    Statement select(
        *db_, std::string("SELECT ") + kPatientColumns +
                  " FROM patients WHERE code = ?1 OR code_key = ?2 ORDER BY code = ?1 DESC, id LIMIT 1");
    const std::string trimmed = trimmed_patient_code(code);
    select.bind(1, trimmed).bind(2, patient_code_key(trimmed));
    if (select.step()) {
        return read_patient(select);
    }
    // A code with U+FFFD may be how a code that is not UTF-8 is shown (an old row, or one another program
    // wrote): find it by what was shown.
    if (trimmed.find("\xEF\xBF\xBD") != std::string::npos) {
        for (Patient& patient : patients()) {
            if (patient.code == trimmed) {
                return patient;
            }
        }
    }
    return std::nullopt;
}

namespace {

/// A manual assessment has no jog; a device one has its speed, and its jog run is this patient's jog.
void check_origin(const SessionStore& store, std::int64_t patient_id, const AssessmentOrigin& origin) {
    if (origin.source == AssessmentSource::kManual) {
        if (origin.jog_speed_deg_s || origin.jog_run_id) {
            throw StoreError("a manual assessment has no jog speed and no jog run");
        }
        return;
    }
    const std::optional<double> speed = origin.jog_speed_deg_s;
    if (!speed || !std::isfinite(*speed) || *speed <= 0.0) {
        throw StoreError(
            "an assessment measured on the device needs the jog speed it was measured at (finite, above 0 "
            "deg/s)");
    }
    if (origin.jog_run_id) {
        const std::optional<RunRecord> run = store.run(*origin.jog_run_id);
        if (!run || run->patient_id != patient_id || run->kind != RunKind::kJog) {
            throw StoreError("run " + std::to_string(*origin.jog_run_id) + " is not a jog of this patient's");
        }
    }
}

}  // namespace

RomAssessment SessionStore::add_assessment(std::int64_t patient_id,
                                           const kinematics::RangeOfMotion& pain_free,
                                           const std::string& notes,
                                           const std::optional<std::string>& assessed_at,
                                           const AssessmentOrigin& origin) {
    if (!patient(patient_id)) {
        throw StoreError("no patient with id " + std::to_string(patient_id));
    }
    check_origin(*this, patient_id, origin);
    for (int axis = 0; axis < 3; ++axis) {
        const auto& range = pain_free.axis(axis);
        if (!std::isfinite(range.min_deg) || !std::isfinite(range.max_deg) || range.min_deg > range.max_deg) {
            throw StoreError("a pain-free range must be finite with min <= max (axis " +
                             std::to_string(axis) + ")");
        }
    }
    detail::check_stored_text("assessment notes", notes, detail::TextKind::kMultiline, kNotesMaxCharacters);
    if (assessed_at) {
        detail::check_stored_text("assessment time", *assessed_at, detail::TextKind::kLine, 64);
    }
    Statement insert(
        *db_,
        "INSERT INTO rom_assessments (patient_id, assessed_at, abduction_min_deg, abduction_max_deg, "
        "dorsiflexion_min_deg, dorsiflexion_max_deg, eversion_min_deg, eversion_max_deg, notes, user_id, "
        "source, jog_speed_deg_s, jog_run_id) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, "
        "?13) RETURNING id");
    insert.bind(1, patient_id).bind(2, assessed_at.value_or(utc_now_iso8601()));
    insert.bind(3, pain_free.abduction.min_deg).bind(4, pain_free.abduction.max_deg);
    insert.bind(5, pain_free.dorsiflexion.min_deg).bind(6, pain_free.dorsiflexion.max_deg);
    insert.bind(7, pain_free.eversion.min_deg).bind(8, pain_free.eversion.max_deg).bind(9, notes);
    insert.bind(10, acting_user_id());
    insert.bind(11, std::string(assessment_source_name(origin.source)))
        .bind(12, origin.jog_speed_deg_s)
        .bind(13, origin.jog_run_id);
    detail::Transaction transaction(*db_);
    insert.step();
    const std::int64_t id = insert.integer(0);
    insert.reset();
    audit_change({"assessment_added", patient(patient_id)->code,
                  "assessment " + std::to_string(id) + ": " + range_text(pain_free)});
    transaction.commit();
    Statement select(*db_,
                     std::string("SELECT ") + kAssessmentColumns + " FROM rom_assessments WHERE id = ?1");
    select.bind(1, id);
    select.step();
    return read_assessment(select);
}

std::vector<RomAssessment> SessionStore::assessments(std::int64_t patient_id) const {
    Statement select(*db_, std::string("SELECT ") + kAssessmentColumns +
                               " FROM rom_assessments WHERE patient_id = ?1 ORDER BY assessed_at, id");
    select.bind(1, patient_id);
    std::vector<RomAssessment> result;
    while (select.step()) {
        result.push_back(read_assessment(select));
    }
    return result;
}

std::optional<RomAssessment> SessionStore::latest_assessment(std::int64_t patient_id) const {
    Statement select(
        *db_, std::string("SELECT ") + kAssessmentColumns +
                  " FROM rom_assessments WHERE patient_id = ?1 ORDER BY assessed_at DESC, id DESC LIMIT 1");
    select.bind(1, patient_id);
    return select.step() ? std::optional(read_assessment(select)) : std::nullopt;
}

StoredPlan SessionStore::save_plan(const SessionPlan& plan, std::optional<std::int64_t> patient_id) {
    check_plan(plan);
    detail::check_utf8("plan name", plan.name);
    detail::check_utf8("plan patient code", plan.patient_code.value_or(""));
    detail::check_utf8("plan source", plan.source);
    detail::check_utf8("plan notes", plan.notes);
    for (std::size_t i = 0; i < plan.exercises.size(); ++i) {
        detail::check_utf8("plan exercises[" + std::to_string(i) + "].notes", plan.exercises[i].notes);
    }
    detail::Transaction transaction(*db_);
    std::optional<std::string> patient_code;
    if (patient_id) {
        const auto patient = this->patient(*patient_id);
        if (!patient) {
            throw StoreError("no patient with id " + std::to_string(*patient_id));
        }
        patient_code = patient->code;
    }
    std::optional<std::int64_t> id;
    if (patient_id) {
        // Saved again under the same name: the patient's list keeps one entry per plan, the newest.
        Statement same_name(*db_,
                            "SELECT id FROM plans WHERE patient_id = ?1 AND name = ?2 ORDER BY id DESC");
        same_name.bind(1, *patient_id).bind(2, plan.name);
        if (same_name.step()) {
            id = same_name.integer(0);
            Statement update(*db_,
                             "UPDATE plans SET plan_json = ?2, created_at = ?3, user_id = ?4 WHERE id = ?1");
            update.bind(1, *id).bind(2, plan_to_json(plan)).bind(3, utc_now_iso8601());
            update.bind(4, acting_user_id());
            update.run();
        }
    }
    if (!id) {
        Statement insert(*db_,
                         "INSERT INTO plans (patient_id, name, plan_json, created_at, user_id) "
                         "VALUES (?1, ?2, ?3, ?4, ?5) RETURNING id");
        insert.bind(1, patient_id).bind(2, plan.name).bind(3, plan_to_json(plan)).bind(4, utc_now_iso8601());
        insert.bind(5, acting_user_id());
        insert.step();
        id = insert.integer(0);
        insert.reset();
    }
    audit_change({"plan_saved", patient_code,
                  "plan " + std::to_string(*id) + " " + detail::printable_quote(plan.name)});
    transaction.commit();
    return *this->plan(*id);
}

std::vector<StoredPlan> SessionStore::plans(std::optional<std::int64_t> patient_id) const {
    Statement select(*db_, std::string("SELECT ") + kPlanColumns +
                               " FROM plans WHERE (?1 IS NULL AND patient_id IS NULL) OR patient_id = ?1 "
                               "ORDER BY created_at, id");
    select.bind(1, patient_id);
    std::vector<StoredPlan> result;
    while (select.step()) {
        result.push_back(read_plan(select));
    }
    return result;
}

std::optional<StoredPlan> SessionStore::plan(std::int64_t id) const {
    Statement select(*db_, std::string("SELECT ") + kPlanColumns + " FROM plans WHERE id = ?1");
    select.bind(1, id);
    return select.step() ? std::optional(read_plan(select)) : std::nullopt;
}

RunRecord SessionStore::begin_run(const NewRun& run) {
    if (!patient(run.patient_id)) {
        throw StoreError("no patient with id " + std::to_string(run.patient_id));
    }
    if (run.profile_json.empty()) {
        throw StoreError("a run must freeze a copy of its device profile");
    }
    detail::check_utf8("the run's plan", run.plan_json);
    detail::check_utf8("the run's device profile", run.profile_json);
    detail::check_utf8("the run's device name", run.device);
    Statement insert(
        *db_,
        "INSERT INTO runs (patient_id, plan_id, plan_name, plan_json, profile_json, device, started_at, "
        "foot_side, user_id, kind) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10) RETURNING id");
    insert.bind(1, run.patient_id)
        .bind(2, run.plan_id)
        .bind(3, plan_name_of(run.plan_json))
        .bind(4, run.plan_json);
    insert.bind(5, run.profile_json).bind(6, run.device).bind(7, utc_now_iso8601());
    insert.bind(8, side_name(run.side)).bind(9, acting_user_id());
    insert.bind(10, std::string(run_kind_name(run.kind)));
    detail::Transaction transaction(*db_);
    std::int64_t id = 0;
    try {
        insert.step();
        id = insert.integer(0);
        insert.reset();
    } catch (const StoreError&) {
        if (db_->last_failure() == detail::FailureKind::kForeignKeyViolation) {
            throw StoreError("no plan with id " + std::to_string(run.plan_id.value_or(0)));
        }
        throw;
    }
    const RunRecord started = *this->run(id);
    audit_change({"run_started", started.patient_code,
                  "run " + std::to_string(started.id) + ": plan " +
                      detail::printable_quote(started.plan_name) + " on " +
                      (run.device.empty() ? std::string("no device named") : run.device) + ", " +
                      std::string(side_name(run.side)) + " foot"});
    transaction.commit();
    return started;
}

void SessionStore::finish_run(std::int64_t run_id, RunOutcome outcome,
                              const std::optional<std::string>& ended_at) {
    if (ended_at) {
        detail::check_stored_text("the run's end time", *ended_at, detail::TextKind::kLine, 64);
    }
    Statement update(*db_, "UPDATE runs SET ended_at = ?2, outcome = ?3 WHERE id = ?1");
    update.bind(1, run_id).bind(2, ended_at.value_or(utc_now_iso8601())).bind(3, outcome_name(outcome));
    detail::Transaction transaction(*db_);
    if (update.run() == 0) {
        throw StoreError("no run with id " + std::to_string(run_id));
    }
    audit_change({"run_finished", this->run(run_id)->patient_code,
                  "run " + std::to_string(run_id) + ": " + std::string(outcome_name(outcome))});
    transaction.commit();
}

std::vector<RunRecord> SessionStore::runs(std::optional<std::int64_t> patient_id) const {
    Statement select(*db_, std::string(kRunSelect) +
                               "WHERE ?1 IS NULL OR r.patient_id = ?1 ORDER BY r.started_at DESC, r.id DESC");
    select.bind(1, patient_id);
    std::vector<RunRecord> result;
    while (select.step()) {
        result.push_back(read_run(select));
    }
    return result;
}

std::optional<RunRecord> SessionStore::run(std::int64_t run_id) const {
    Statement select(*db_, std::string(kRunSelect) + "WHERE r.id = ?1");
    select.bind(1, run_id);
    return select.step() ? std::optional(read_run(select)) : std::nullopt;
}

namespace {

// In the order of the INSERT's ?1..?27 and of append_sample_copy_row's fields.
constexpr const char* kSampleColumns =
    "run_id, sequence, t_s, exercise, repetition, phase, "
    "psi_rad, theta_rad, phi_rad, psi_rate_rad_s, theta_rate_rad_s, phi_rate_rad_s, "
    "l1_m, l2_m, l3_m, v1_m_s, v2_m_s, v3_m_s, "
    "measured_l1_m, measured_l2_m, measured_l3_m, measured_psi_rad, measured_theta_rad, measured_phi_rad, "
    "device_time_s, device_state, device_fault_bits";

/// One sample as a row of COPY's text format, its columns in kSampleColumns' order.
void append_sample_copy_row(std::string& block, std::int64_t run_id, const LoggedSample& sample) {
    const TrajectorySample& c = sample.commanded;
    auto field = [&block](const std::string& text) {
        block += text;
        block += '\t';
    };
    auto real = [&](double value) { field(detail::float8_text(value)); };
    auto optional_vector = [&](const auto& vector) {
        for (int i = 0; i < 3; ++i) {
            field(vector ? detail::float8_text((*vector)[i]) : std::string(detail::kCopyNull));
        }
    };
    field(std::to_string(run_id));
    field(std::to_string(sample.sequence));
    real(c.t_s);
    field(std::to_string(c.exercise_index));
    field(std::to_string(c.repetition));
    field(std::to_string(static_cast<int>(c.phase)));
    for (const Eigen::Vector3d* vector :
         {&c.angles_rad, &c.angular_velocity_rad_s, &c.lengths_m, &c.leg_speeds_m_s}) {
        for (int i = 0; i < 3; ++i) {
            real((*vector)[i]);
        }
    }
    optional_vector(sample.measured_lengths_m);
    optional_vector(sample.measured_angles_rad);
    if (sample.device) {
        real(sample.device->device_time_s);
        detail::append_copy_text(block, detail::with_replacement_characters(sample.device->state));
        block += '\t';
        block += std::to_string(sample.device->fault_bits);
    } else {
        block += std::string(detail::kCopyNull) + '\t' + std::string(detail::kCopyNull) + '\t' +
                 std::string(detail::kCopyNull);
    }
    block += '\n';
}

}  // namespace

void SessionStore::append(std::int64_t run_id, std::span<const LoggedSample> samples,
                          std::span<const Measurement> measurements, std::span<const RunEvent> events) {
    detail::Transaction transaction(*db_);
    if (auto* server = dynamic_cast<detail::PostgresConnection*>(db_.get());
        server != nullptr && !samples.empty()) {
        // On a server the samples go by COPY: one round trip for the batch, where an INSERT each took one per
        // sample (docs/benchmarks.md). A long backlog (an outage's) goes in several, each one statement well
        // within the statement deadline.
        for (std::size_t first = 0; first < samples.size(); first += kSamplesPerCopy) {
            const std::size_t end = std::min(samples.size(), first + kSamplesPerCopy);
            std::size_t next = first;
            server->copy_in(std::string("samples (") + kSampleColumns + ")", [&](std::string& block) {
                for (; next < end && block.size() < (1u << 20); ++next) {
                    append_sample_copy_row(block, run_id, samples[next]);
                }
                return next < end;
            });
        }
    } else if (!samples.empty()) {
        Statement insert(*db_,
                         std::string("INSERT INTO samples (") + kSampleColumns +
                             ") VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, "
                             "?16, ?17, ?18, ?19, ?20, ?21, ?22, ?23, ?24, ?25, ?26, ?27)");
        for (const LoggedSample& sample : samples) {
            const TrajectorySample& c = sample.commanded;
            insert.bind(1, run_id).bind(2, sample.sequence).bind(3, c.t_s).bind(4, c.exercise_index);
            insert.bind(5, c.repetition).bind(6, static_cast<int>(c.phase));
            for (int i = 0; i < 3; ++i) {
                insert.bind(7 + i, c.angles_rad[i]).bind(10 + i, c.angular_velocity_rad_s[i]);
                insert.bind(13 + i, c.lengths_m[i]).bind(16 + i, c.leg_speeds_m_s[i]);
                if (sample.measured_lengths_m) {
                    insert.bind(19 + i, (*sample.measured_lengths_m)[i]);
                }
                if (sample.measured_angles_rad) {
                    insert.bind(22 + i, (*sample.measured_angles_rad)[i]);
                }
            }
            bind_device_report(insert, 25, sample.device);
            insert.run();
        }
    }
    if (!measurements.empty()) {
        Statement update(
            *db_,
            "UPDATE samples SET measured_l1_m = ?3, measured_l2_m = ?4, measured_l3_m = ?5, "
            "measured_psi_rad = coalesce(?6, measured_psi_rad), "
            "measured_theta_rad = coalesce(?7, measured_theta_rad), "
            "measured_phi_rad = coalesce(?8, measured_phi_rad), "
            "device_time_s = coalesce(?9, device_time_s), device_state = coalesce(?10, device_state), "
            "device_fault_bits = coalesce(?11, device_fault_bits) WHERE run_id = ?1 AND sequence = ?2");
        for (const Measurement& measurement : measurements) {
            update.bind(1, run_id).bind(2, measurement.sequence);
            for (int i = 0; i < 3; ++i) {
                update.bind(3 + i, measurement.lengths_m[i]);
                if (measurement.angles_rad) {
                    update.bind(6 + i, (*measurement.angles_rad)[i]);
                }
            }
            bind_device_report(update, 9, measurement.device);
            update.run();
        }
    }
    if (!events.empty()) {
        Statement insert(*db_,
                         "INSERT INTO events (run_id, t_s, kind, message, code, args) "
                         "VALUES (?1, ?2, ?3, ?4, ?5, ?6)");
        for (const RunEvent& event : events) {
            insert.bind(1, run_id)
                .bind(2, event.t_s)
                .bind(3, event_kind_name(event.kind))
                .bind(4, detail::with_replacement_characters(event.message))
                .bind(5, detail::with_replacement_characters(event.code))
                .bind(6, detail::event_args_to_text(event.args));
            insert.run();
        }
    }
    transaction.commit();
}

std::vector<LoggedSample> SessionStore::samples(std::int64_t run_id) const {
    Statement select(
        *db_,
        "SELECT sequence, t_s, exercise, repetition, phase, psi_rad, theta_rad, phi_rad, "
        "psi_rate_rad_s, theta_rate_rad_s, phi_rate_rad_s, l1_m, l2_m, l3_m, v1_m_s, v2_m_s, v3_m_s, "
        "measured_l1_m, measured_l2_m, measured_l3_m, measured_psi_rad, measured_theta_rad, "
        "measured_phi_rad, device_time_s, device_state, device_fault_bits FROM samples WHERE run_id = ?1 "
        "ORDER BY sequence");
    select.bind(1, run_id);
    std::vector<LoggedSample> result;
    while (select.step()) {
        LoggedSample sample;
        sample.sequence = select.integer(0);
        TrajectorySample& c = sample.commanded;
        c.t_s = select.real(1);
        c.exercise_index = static_cast<int>(select.integer(2));
        c.repetition = static_cast<int>(select.integer(3));
        c.phase = static_cast<SamplePhase>(select.integer(4));
        for (int i = 0; i < 3; ++i) {
            c.angles_rad[i] = select.real(5 + i);
            c.angular_velocity_rad_s[i] = select.real(8 + i);
            c.lengths_m[i] = select.real(11 + i);
            c.leg_speeds_m_s[i] = select.real(14 + i);
        }
        if (!select.is_null(17)) {
            sample.measured_lengths_m =
                kinematics::LegLengths(select.real(17), select.real(18), select.real(19));
        }
        if (!select.is_null(20)) {
            sample.measured_angles_rad =
                kinematics::Angles(select.real(20), select.real(21), select.real(22));
        }
        if (!select.is_null(23)) {
            sample.device = DeviceReport{select.real(23), select.text(24),
                                         static_cast<std::uint32_t>(select.integer(25))};
        }
        result.push_back(sample);
    }
    return result;
}

std::int64_t SessionStore::sample_count(std::int64_t run_id) const {
    Statement select(*db_, "SELECT count(*) FROM samples WHERE run_id = ?1");
    select.bind(1, run_id);
    select.step();
    return select.integer(0);
}

std::vector<StoredEvent> SessionStore::events(std::int64_t run_id) const {
    Statement select(*db_,
                     "SELECT id, run_id, t_s, kind, message, code, args FROM events WHERE run_id = ?1 "
                     "ORDER BY t_s, id");
    select.bind(1, run_id);
    std::vector<StoredEvent> result;
    while (select.step()) {
        StoredEvent stored;
        stored.id = select.integer(0);
        stored.run_id = select.integer(1);
        stored.event.t_s = select.real(2);
        stored.event.kind = event_kind_from_name(select.text(3)).value_or(EventKind::kNote);
        stored.event.message = select.text(4);
        stored.event.code = select.text(5);
        stored.event.args = detail::event_args_from_text(select.text(6));
        result.push_back(stored);
    }
    return result;
}

void SessionStore::add_event(std::int64_t run_id, const RunEvent& event) {
    append(run_id, {}, {}, std::span<const RunEvent>(&event, 1));
}

std::vector<AchievedRange> SessionStore::achieved_ranges(std::int64_t patient_id) const {
    Statement select(
        *db_,
        "SELECT r.id, r.started_at, r.outcome, count(s.sequence), "
        "min(s.psi_rad), max(s.psi_rad), min(s.theta_rad), max(s.theta_rad), min(s.phi_rad), "
        "max(s.phi_rad), count(s.measured_psi_rad), min(s.measured_psi_rad), max(s.measured_psi_rad), "
        "min(s.measured_theta_rad), max(s.measured_theta_rad), min(s.measured_phi_rad), "
        "max(s.measured_phi_rad), r.foot_side, (SELECT u.name FROM users u WHERE u.id = r.user_id) "
        "FROM runs r LEFT JOIN samples s ON s.run_id = r.id "
        "WHERE r.patient_id = ?1 AND r.kind = 'plan' GROUP BY r.id ORDER BY r.started_at, r.id");
    select.bind(1, patient_id);
    std::vector<AchievedRange> result;
    const double to_deg = 180.0 / std::numbers::pi;
    while (select.step()) {
        AchievedRange achieved;
        achieved.run_id = select.integer(0);
        achieved.started_at = select.text(1);
        if (const auto outcome = select.optional_text(2)) {
            achieved.outcome = outcome_from_name(*outcome);
        }
        achieved.sample_count = select.integer(3);
        achieved.measured = select.integer(10) > 0;
        const int first = achieved.measured ? 11 : 4;
        achieved.range.abduction = {select.real(first) * to_deg, select.real(first + 1) * to_deg};
        achieved.range.dorsiflexion = {select.real(first + 2) * to_deg, select.real(first + 3) * to_deg};
        achieved.range.eversion = {select.real(first + 4) * to_deg, select.real(first + 5) * to_deg};
        // Samples hold the platform's angles; runs from before the foot was recorded hold the plan's.
        if (const auto stored_side = select.optional_text(17)) {
            if (const auto side = side_from_name(*stored_side)) {
                achieved.range = kinematics::clinical_range(achieved.range, *side);
            }
        }
        achieved.user_name = select.optional_text(18);
        result.push_back(achieved);
    }
    return result;
}

std::optional<std::int64_t> SessionStore::acting_user_id() const {
    return acting_user_ ? std::optional(acting_user_->id) : std::nullopt;
}

std::int64_t SessionStore::user_count() const {
    Statement select(*db_, "SELECT count(*) FROM users");
    select.step();
    return select.integer(0);
}

UserAccount SessionStore::add_user(const NewUserAccount& user) {
    check_user_name(user.name);
    if (user.password_hash.empty()) {
        throw StoreError("user " + detail::printable_quote(user.name) + " needs a password hash");
    }
    Statement insert(*db_,
                     "INSERT INTO users (name, name_key, role, password_hash, created_at) "
                     "VALUES (?1, ?2, ?3, ?4, ?5)");
    insert.bind(1, user.name).bind(2, detail::fold_case(user.name)).bind(3, role_name(user.role));
    insert.bind(4, user.password_hash).bind(5, utc_now_iso8601());
    detail::Transaction transaction(*db_);
    try {
        insert.run();
    } catch (const StoreError&) {
        if (is_unique_violation(*db_)) {
            throw StoreError("user " + detail::printable_quote(user.name) +
                             " already exists (names are unique regardless of case); nothing was written");
        }
        throw;
    }
    audit_change({"user_added", std::nullopt, user.name + " (" + std::string(role_name(user.role)) + ")"});
    transaction.commit();
    return *user_by_name(user.name);
}

std::vector<UserAccount> SessionStore::users() const {
    Statement select(*db_, std::string("SELECT ") + kUserColumns + " FROM users ORDER BY name_key");
    std::vector<UserAccount> result;
    while (select.step()) {
        result.push_back(read_user(select));
    }
    return result;
}

std::optional<UserAccount> SessionStore::user_by_name(const std::string& name) const {
    Statement select(*db_, std::string("SELECT ") + kUserColumns + " FROM users WHERE name_key = ?1");
    select.bind(1, detail::fold_case(name));
    return select.step() ? std::optional(read_user(select)) : std::nullopt;
}

void SessionStore::set_password_hash(std::int64_t user_id, const std::string& password_hash) {
    if (password_hash.empty()) {
        throw StoreError("a password hash cannot be empty");
    }
    Statement update(*db_,
                     "UPDATE users SET password_hash = ?2, failed_logins = 0, last_failure_at = NULL "
                     "WHERE id = ?1");
    update.bind(1, user_id).bind(2, password_hash);
    detail::Transaction transaction(*db_);
    if (update.run() == 0) {
        throw StoreError("no user with id " + std::to_string(user_id));
    }
    Statement name(*db_, "SELECT name FROM users WHERE id = ?1");
    name.bind(1, user_id);
    name.step();
    audit_change({"password_changed", std::nullopt, "password of " + name.text(0)});
    transaction.commit();
}

UserAccount SessionStore::user_to_change(std::int64_t user_id) {
    // Every user change holds the audit chain's lock from here to its commit: two consoles on one server
    // then change users in turn, and neither can take away the last admin while the other does.
    db_->lock_audit_chain();
    Statement select(*db_, std::string("SELECT ") + kUserColumns + " FROM users WHERE id = ?1");
    select.bind(1, user_id);
    if (!select.step()) {
        throw StoreError("no user with id " + std::to_string(user_id) + "; nothing was changed");
    }
    return read_user(select);
}

void SessionStore::keep_an_admin_besides(const UserAccount& user, const char* change) {
    Statement others(*db_,
                     "SELECT count(*) FROM users WHERE role = 'admin' AND disabled_at IS NULL AND id <> ?1");
    others.bind(1, user.id);
    others.step();
    if (others.integer(0) == 0) {
        throw StoreError(detail::printable_quote(user.name) + " is the only admin who may log in: " + change +
                         " would leave nobody to manage users and device profiles (make another user an "
                         "admin first); nothing was changed");
    }
}

void SessionStore::set_user_role(std::int64_t user_id, UserRole role) {
    detail::Transaction transaction(*db_);
    const UserAccount user = user_to_change(user_id);
    if (user.role == role) {
        return;
    }
    if (user.role == UserRole::kAdmin && user.may_log_in()) {
        keep_an_admin_besides(user, "making them a therapist");
    }
    Statement update(*db_, "UPDATE users SET role = ?2 WHERE id = ?1");
    update.bind(1, user_id).bind(2, role_name(role));
    update.run();
    audit_change(
        {"user_role_changed", std::nullopt,
         user.name + ": " + std::string(role_name(user.role)) + " -> " + std::string(role_name(role))});
    transaction.commit();
}

void SessionStore::set_user_disabled(std::int64_t user_id, bool disabled) {
    detail::Transaction transaction(*db_);
    const UserAccount user = user_to_change(user_id);
    if (user.may_log_in() != disabled) {
        return;
    }
    if (disabled && user.role == UserRole::kAdmin) {
        keep_an_admin_besides(user, "disabling their account");
    }
    Statement update(*db_, "UPDATE users SET disabled_at = ?2 WHERE id = ?1");
    update.bind(1, user_id).bind(2, disabled ? std::optional(utc_now_iso8601()) : std::nullopt);
    update.run();
    audit_change({disabled ? "user_disabled" : "user_enabled", std::nullopt,
                  user.name + " (" + std::string(role_name(user.role)) + ")"});
    transaction.commit();
}

void SessionStore::record_failed_login(std::int64_t user_id, const std::string& at) {
    Statement update(
        *db_, "UPDATE users SET failed_logins = failed_logins + 1, last_failure_at = ?2 WHERE id = ?1");
    update.bind(1, user_id).bind(2, at);
    update.run();
}

void SessionStore::clear_failed_logins(std::int64_t user_id) {
    Statement update(*db_, "UPDATE users SET failed_logins = 0, last_failure_at = NULL WHERE id = ?1");
    update.bind(1, user_id);
    update.run();
}

void SessionStore::set_acting_user(std::optional<UserAccount> user) {
    acting_user_ = std::move(user);
}

void SessionStore::set_audit_seal(AuditSeal seal) {
    seal_ = std::move(seal);
}

void SessionStore::audit_change(const NewAuditEntry& entry) {
    if (seal_) {
        append_audit_entry(entry);
    }
}

AuditEntry SessionStore::record_audit(const NewAuditEntry& entry) {
    if (!seal_) {
        throw StoreError("this connection has no audit seal: nothing can be added to the audit trail");
    }
    detail::Transaction transaction(*db_);
    AuditEntry appended = append_audit_entry(entry);
    transaction.commit();
    return appended;
}

AuditEntry SessionStore::append_audit_entry(const NewAuditEntry& entry) {
    // Two consoles on one server append in turn, each after the other's last entry.
    db_->lock_audit_chain();
    AuditEntry appended;
    appended.id = 1;
    appended.previous_hash = kAuditGenesisHash;
    {
        Statement last(*db_, "SELECT id, hash FROM audit ORDER BY id DESC LIMIT 1");
        if (last.step()) {
            appended.id = last.integer(0) + 1;
            appended.previous_hash = last.raw_text(1);
        }
    }
    appended.at = utc_now_iso8601();
    if (acting_user_) {
        appended.user_name = acting_user_->name;
    }
    appended.action = detail::with_replacement_characters(entry.action);
    if (entry.patient_code) {
        appended.patient_code = detail::with_replacement_characters(*entry.patient_code);
    }
    appended.detail = detail::with_replacement_characters(entry.detail);
    appended.hash = seal_(appended);
    Statement insert(
        *db_,
        "INSERT INTO audit (id, at, user_name, action, patient_code, detail, previous_hash, hash) "
        "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    insert.bind(1, appended.id).bind(2, appended.at).bind(3, appended.user_name).bind(4, appended.action);
    insert.bind(5, appended.patient_code).bind(6, appended.detail).bind(7, appended.previous_hash);
    insert.bind(8, appended.hash);
    insert.run();
    return appended;
}

namespace {

/// The columns of SELECT id, at, user_name, action, patient_code, detail, previous_hash, hash.
AuditEntry audit_entry_from(const detail::Statement& select) {
    AuditEntry entry;
    entry.id = select.integer(0);
    entry.at = select.raw_text(1);
    entry.user_name = select.is_null(2) ? std::nullopt : std::optional(select.raw_text(2));
    entry.action = select.raw_text(3);
    entry.patient_code = select.is_null(4) ? std::nullopt : std::optional(select.raw_text(4));
    entry.detail = select.raw_text(5);
    entry.previous_hash = select.raw_text(6);
    entry.hash = select.raw_text(7);
    return entry;
}

}  // namespace

std::vector<AuditEntry> SessionStore::audit_entries(const AuditFilter& filter) const {
    // Patient codes and user names are matched as they are kept (exactly).
    Statement select(
        *db_,
        "SELECT id, at, user_name, action, patient_code, detail, previous_hash, hash FROM audit "
        "WHERE (?1 IS NULL OR patient_code = ?1) AND (?2 IS NULL OR user_name = ?2) ORDER BY id");
    select.bind(1, filter.patient_code).bind(2, filter.user_name);
    std::vector<AuditEntry> result;
    while (select.step()) {
        result.push_back(audit_entry_from(select));
    }
    return result;
}

std::optional<AuditEntry> SessionStore::last_audit_entry() const {
    Statement select(*db_,
                     "SELECT id, at, user_name, action, patient_code, detail, previous_hash, hash FROM audit "
                     "ORDER BY id DESC LIMIT 1");
    return select.step() ? std::optional(audit_entry_from(select)) : std::nullopt;
}

}  // namespace talus::sessions
