#pragma once
// The clinic's database, an SQLite file or a PostgreSQL server (store_location.hpp): patients, their
// range-of-motion assessments, plans, runs with frozen plan and profile, every streamed sample and every
// event. Schema versioned with PRAGMA user_version and migrated forward on open; WAL journal, foreign keys
// on, a busy timeout so that a reader and the sample writer can work on the same file at once; every
// statement prepared with bound parameters.
//
// The file holds health data: it is created 0600 (and any directory made for it 0700) whatever the umask,
// and an existing file open to its group or to others is tightened to 0600 with a note in notices(). On
// open, before anything is written: a schema version this program does not know (negative, or newer) is
// refused, and the file is checked with PRAGMA quick_check (the whole file up to 64 MiB; beyond that every
// table but the samples, which talus-cli db check reads); a damaged file is a DamagedDatabaseError that
// says so, that nothing was changed and how to check it.
//
// Text is valid UTF-8 everywhere: what does not follow the rules of patient.hpp is refused before any write;
// a row an older talus wrote with other bytes is read with U+FFFD in their place (Patient::repaired_fields).
//
// On PostgreSQL (docs/clinic-database.md) the schema is the same, migration for migration, with its version
// in the table talus_schema; the file's checks and permissions are the server's business there, and
// set_max_page_count and integrity_check are SQLite's alone.
//
// Threads: one SessionStore is one connection and belongs to one thread at a time. Open another
// SessionStore on the same location for another thread (the SampleWriter does that for its own thread).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "talus/kinematics/device_profile.hpp"
#include "talus/sessions/audit_entry.hpp"
#include "talus/sessions/cait_record.hpp"
#include "talus/sessions/logged_sample.hpp"
#include "talus/sessions/pain_rating.hpp"
#include "talus/sessions/patient.hpp"
#include "talus/sessions/rom_assessment.hpp"
#include "talus/sessions/run_event.hpp"
#include "talus/sessions/run_record.hpp"
#include "talus/sessions/session_plan.hpp"
#include "talus/sessions/store_deadlines.hpp"
#include "talus/sessions/store_error.hpp"
#include "talus/sessions/store_location.hpp"
#include "talus/sessions/user_account.hpp"

namespace talus::sessions {

namespace detail {
class Connection;
class SqliteConnection;
}  // namespace detail

/// The schema version this program writes; older files are migrated forward, newer ones refused.
inline constexpr int kSchemaVersion = 11;

struct StoredPlan {
    std::int64_t id = 0;
    std::optional<std::int64_t> patient_id;  // absent for a template
    std::string name;
    std::string plan_json;
    std::string created_at;
    std::optional<std::string> saved_by;  // the user who saved it last; none before accounts
};

struct StoredEvent {
    std::int64_t id = 0;
    std::int64_t run_id = 0;
    RunEvent event;
};

/// The extremes of one run's angles, for progress plots.
struct AchievedRange {
    std::int64_t run_id = 0;
    std::string started_at;
    std::optional<RunOutcome> outcome;
    kinematics::RangeOfMotion range;  // degrees, the foot's (mirrored back from the platform's)
    bool measured = false;            // from measured angles (true) or, when none were logged, commanded ones
    std::int64_t sample_count = 0;
    std::optional<std::string> user_name;  // who started the run; none before accounts
};

/// What opening checks. kNone is for a second connection to a file another one has just checked (the
/// SampleWriter's).
enum class OpenCheck { kQuick, kNone };

class SessionStore {
  public:
    /// Opens or creates the file (and its parent directories), or connects to the server, and migrates the
    /// database to kSchemaVersion. Throws StoreError naming the file (or the URI without its password) when
    /// it cannot be opened, is not a talus database or has a schema version this program does not know, and
    /// DamagedDatabaseError when the check finds a file damaged. Every statement is bounded by `deadlines`
    /// (store_deadlines.hpp): past one it fails with a StoreError, as a refusal would.
    explicit SessionStore(const StoreLocation& location, OpenCheck check = OpenCheck::kQuick,
                          StoreDeadlines deadlines = {});
    ~SessionStore();
    SessionStore(const SessionStore&) = delete;
    SessionStore& operator=(const SessionStore&) = delete;
    SessionStore(SessionStore&&) noexcept;
    SessionStore& operator=(SessionStore&&) noexcept;

    const StoreLocation& location() const { return location_; }
    StoreBackend backend() const { return location_.backend(); }
    /// The file; for a server, its URI without the password (location().display()), for messages.
    const std::filesystem::path& file() const { return location_.file(); }
    /// What opening did or found that the user should hear about: permissions tightened, codes of old
    /// patients that differ only in case. Empty when there was nothing to say.
    const std::vector<std::string>& notices() const { return notices_; }
    int schema_version() const;
    /// "ok", or what PRAGMA integrity_check reports (PostgreSQL checks its own pages: always "ok").
    std::string integrity_check() const;
    /// A ceiling on the file's size, in pages, for this connection (PRAGMA max_page_count): a write past it
    /// fails with SQLITE_FULL exactly as on a full disk. For a writer that must stay within a quota, and for
    /// tests of what a full disk does. SQLite only: a StoreError on PostgreSQL.
    void set_max_page_count(std::int64_t pages);
    /// Called over and over, on the calling thread, while a statement waits for the database (a lock, a
    /// silent server), until its deadline: the sample writer spools its waiting rows from it.
    void set_wait_hook(std::function<void()> hook);

    // Patients (text rules in patient.hpp). The code is unique regardless of case: adding it twice is a
    // StoreError naming the code. Looked up by code: the exact code first, else the same code in any case.
    Patient add_patient(const NewPatient& patient);
    void update_patient(const Patient& patient);
    std::vector<Patient> patients() const;
    std::optional<Patient> patient(std::int64_t id) const;
    std::optional<Patient> patient_by_code(const std::string& code) const;

    // Range-of-motion assessments; assessed_at defaults to now. A device measurement names its jog speed
    // (finite, above 0) and may name its jog run (this patient's, a jog).
    RomAssessment add_assessment(std::int64_t patient_id, const kinematics::RangeOfMotion& pain_free,
                                 const std::string& notes = {},
                                 const std::optional<std::string>& assessed_at = std::nullopt,
                                 const AssessmentOrigin& origin = {});
    std::vector<RomAssessment> assessments(std::int64_t patient_id) const;  // oldest first
    std::optional<RomAssessment> latest_assessment(std::int64_t patient_id) const;

    // Plans (the JSON of plan_to_json), for a patient or as templates. A plan saved for a patient under a
    // name that patient already has replaces it (same id, this plan, created_at now): saving again is not a
    // second entry. Runs keep their own frozen copy, so what an earlier run played is not changed.
    StoredPlan save_plan(const SessionPlan& plan, std::optional<std::int64_t> patient_id = std::nullopt);
    std::vector<StoredPlan> plans(std::optional<std::int64_t> patient_id = std::nullopt) const;
    std::optional<StoredPlan> plan(std::int64_t id) const;

    // Runs.
    RunRecord begin_run(const NewRun& run);
    /// ended_at defaults to now (a recovery file brings the time the run really ended).
    void finish_run(std::int64_t run_id, RunOutcome outcome,
                    const std::optional<std::string>& ended_at = std::nullopt);
    std::vector<RunRecord> runs(std::optional<std::int64_t> patient_id = std::nullopt) const;  // newest first
    std::optional<RunRecord> run(std::int64_t run_id) const;

    // Samples and events (the SampleWriter calls these from its thread, one transaction per batch).
    void append(std::int64_t run_id, std::span<const LoggedSample> samples,
                std::span<const Measurement> measurements = {}, std::span<const RunEvent> events = {});
    std::vector<LoggedSample> samples(std::int64_t run_id) const;  // by sequence
    std::int64_t sample_count(std::int64_t run_id) const;
    std::vector<StoredEvent> events(std::int64_t run_id) const;  // by time
    void add_event(std::int64_t run_id, const RunEvent& event);

    /// Per run of a plan of the patient's (jogs are not sessions), oldest first: the extremes reached on each
    /// axis.
    std::vector<AchievedRange> achieved_ranges(std::int64_t patient_id) const;

    // Accounts (user_account.hpp). The store keeps them; who may add whom, the hashing and the slowdown
    // after failures are the caller's (clinic/accounts.hpp). A name is unique regardless of case: adding it
    // twice is a StoreError naming it.
    std::int64_t user_count() const;
    UserAccount add_user(const NewUserAccount& user);
    std::vector<UserAccount> users() const;  // by name
    std::optional<UserAccount> user_by_name(const std::string& name) const;
    void set_password_hash(std::int64_t user_id, const std::string& password_hash);
    /// A user's role, and whether they may log in (a disabled account keeps its name on what it made).
    /// A change that would leave no admin who may log in is a StoreError naming the user, and changes
    /// nothing; so is an unknown id. Setting what already is changes nothing and audits nothing.
    void set_user_role(std::int64_t user_id, UserRole role);
    void set_user_disabled(std::int64_t user_id, bool disabled);
    /// One more failed login, at `at` (ISO 8601 UTC); clear_failed_logins after a good one.
    void record_failed_login(std::int64_t user_id, const std::string& at);
    void clear_failed_logins(std::int64_t user_id);
    /// Who acts on this connection from now on: every plan, assessment and run written carries them, and
    /// every audit entry names them. None (the default) on a database without accounts.
    void set_acting_user(std::optional<UserAccount> user);
    const std::optional<UserAccount>& acting_user() const { return acting_user_; }

    // The audit trail (audit_entry.hpp). Once a seal is set, every change this store makes (patients,
    // assessments, plans, runs and their outcomes, users and passwords) appends its entry in the change's
    // own transaction; record_audit adds the rest (logins, reads). Without a seal nothing is audited, and
    // record_audit is a StoreError.
    void set_audit_seal(AuditSeal seal);
    bool audits() const { return static_cast<bool>(seal_); }
    AuditEntry record_audit(const NewAuditEntry& entry);
    std::vector<AuditEntry> audit_entries(const AuditFilter& filter = {}) const;  // oldest first
    /// The newest entry (the trail's end, for an anchor kept elsewhere); none for an empty trail.
    std::optional<AuditEntry> last_audit_entry() const;
    // Pain (pain_rating.hpp; pain_records.cpp). Ratings are refused, naming what is wrong, outside 0..10.
    /// Records the ratings given (either or both; one not given keeps what was recorded) for a run of this
    /// patient. Refuses a run that is not this patient's, and a call that gives neither.
    void record_pain(std::int64_t patient_id, std::int64_t run_id, const PainRatings& ratings);
    PainRatings pain_ratings(std::int64_t run_id) const;
    PainEvent add_pain_event(std::int64_t run_id, const NewPainEvent& event);
    /// The rating recorded for a pain event (again: the last one counts).
    void rate_pain_event(std::int64_t pain_event_id, int rating);
    std::vector<PainEvent> pain_events(std::int64_t run_id) const;  // by time
    /// "Stop the session when pain reaches N" (1..10), or none.
    void set_pain_stop_rule(std::int64_t patient_id, std::optional<int> stop_at);
    std::optional<int> pain_stop_rule(std::int64_t patient_id) const;

    // CAIT questionnaires (cait.hpp; cait_records.cpp): answers with a problem are refused naming the item.
    CaitRecord add_cait(std::int64_t patient_id, const NewCaitRecord& record);
    std::vector<CaitRecord> cait_records(std::int64_t patient_id) const;  // oldest first

  private:
    void open_sqlite(OpenCheck check);
    void open_postgres();
    /// The SQLite connection, for what only SQLite has; a StoreError on PostgreSQL.
    detail::SqliteConnection& sqlite() const;
    int read_known_version() const;
    void migrate(int version);
    void write_schema_version(int version);
    /// Appends the entry when there is a seal; the caller holds a transaction.
    void audit_change(const NewAuditEntry& entry);
    AuditEntry append_audit_entry(const NewAuditEntry& entry);
    /// The user, read with the audit chain's lock held (the caller holds a transaction).
    UserAccount user_to_change(std::int64_t user_id);
    /// A StoreError unless an admin who may log in is left when `user` no longer is one.
    void keep_an_admin_besides(const UserAccount& user, const char* change);
    std::optional<std::int64_t> acting_user_id() const;
    StoreLocation location_;
    StoreDeadlines deadlines_;
    std::vector<std::string> notices_;
    std::unique_ptr<detail::Connection> db_;
    std::optional<UserAccount> acting_user_;
    AuditSeal seal_;
};

/// Now as ISO 8601 UTC with seconds ("2026-12-14T00:45:42Z").
std::string utc_now_iso8601();

}  // namespace talus::sessions
