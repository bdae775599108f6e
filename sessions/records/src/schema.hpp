#pragma once
// Internal: the SQLite schema as forward migrations; migration i takes user_version i to i + 1, in one
// transaction with its program step (work SQL cannot do) when it has one. PostgreSQL's twin of each is in
// schema_postgres.hpp, under the same number: a new migration goes at the end of both lists.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "connection.hpp"

namespace talus::sessions::detail {

/// Migration 4's program step: every patient's code_key (the case-folded code, which SQLite cannot compute
/// beyond ASCII), then the unique index on it. Codes that already differ only in case are all kept: the
/// first (lowest id) gets the plain key, each later one a key no new code can take, and a note says which
/// to rename.
void fill_patient_code_keys(Connection& db, std::vector<std::string>& notes);

/// talus_meta's keys (migration 12): the database's id, and whether its accounts wait to be sealed.
inline constexpr std::string_view kDatabaseIdKey = "database_id";
inline constexpr std::string_view kAccountsSealKey = "accounts_seal";
inline constexpr std::string_view kAccountsSealPending = "pending";
inline constexpr std::string_view kAccountsSealDone = "sealed";

/// Migration 12's program step: the database's own id (128 random bits as hex, which recovery files name),
/// and, when it has accounts already, the note that they are to be sealed into the audit trail as they are
/// (by the next connection with a seal: SessionStore::set_audit_seal), since a migration cannot seal.
void fill_database_identity(Connection& db, std::vector<std::string>& notes);

struct Migration {
    std::string_view sql;
    void (*program_step)(Connection& db, std::vector<std::string>& notes) = nullptr;
};

inline constexpr std::array<Migration, 12> kMigrations{
    // 1: patients, assessments, plans, runs with frozen plan and profile, events, samples.
    Migration{R"sql(
CREATE TABLE patients (
    id INTEGER PRIMARY KEY,
    code TEXT NOT NULL UNIQUE,
    name TEXT NOT NULL DEFAULT '',
    birth_year INTEGER,
    sport TEXT NOT NULL DEFAULT '',
    injured_side TEXT CHECK (injured_side IN ('left', 'right')),
    notes TEXT NOT NULL DEFAULT '',
    created_at TEXT NOT NULL
);
CREATE TABLE rom_assessments (
    id INTEGER PRIMARY KEY,
    patient_id INTEGER NOT NULL REFERENCES patients(id) ON DELETE CASCADE,
    assessed_at TEXT NOT NULL,
    abduction_min_deg REAL NOT NULL, abduction_max_deg REAL NOT NULL,
    dorsiflexion_min_deg REAL NOT NULL, dorsiflexion_max_deg REAL NOT NULL,
    eversion_min_deg REAL NOT NULL, eversion_max_deg REAL NOT NULL,
    notes TEXT NOT NULL DEFAULT ''
);
CREATE INDEX rom_assessments_by_patient ON rom_assessments(patient_id, assessed_at);
CREATE TABLE plans (
    id INTEGER PRIMARY KEY,
    patient_id INTEGER REFERENCES patients(id) ON DELETE CASCADE,
    name TEXT NOT NULL,
    plan_json TEXT NOT NULL,
    created_at TEXT NOT NULL
);
CREATE TABLE runs (
    id INTEGER PRIMARY KEY,
    patient_id INTEGER NOT NULL REFERENCES patients(id),
    plan_id INTEGER REFERENCES plans(id),
    plan_name TEXT NOT NULL,
    plan_json TEXT NOT NULL,
    profile_json TEXT NOT NULL,
    device TEXT NOT NULL DEFAULT '',
    started_at TEXT NOT NULL,
    ended_at TEXT,
    outcome TEXT CHECK (outcome IN ('completed', 'stopped', 'emergency_stop', 'device_fault'))
);
CREATE INDEX runs_by_patient ON runs(patient_id, started_at);
CREATE TABLE events (
    id INTEGER PRIMARY KEY,
    run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
    t_s REAL NOT NULL,
    kind TEXT NOT NULL,
    message TEXT NOT NULL DEFAULT ''
);
CREATE TABLE samples (
    run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
    sequence INTEGER NOT NULL,
    t_s REAL NOT NULL,
    exercise INTEGER NOT NULL,
    repetition INTEGER NOT NULL,
    phase INTEGER NOT NULL,
    psi_rad REAL NOT NULL, theta_rad REAL NOT NULL, phi_rad REAL NOT NULL,
    psi_rate_rad_s REAL NOT NULL, theta_rate_rad_s REAL NOT NULL, phi_rate_rad_s REAL NOT NULL,
    l1_m REAL NOT NULL, l2_m REAL NOT NULL, l3_m REAL NOT NULL,
    v1_m_s REAL NOT NULL, v2_m_s REAL NOT NULL, v3_m_s REAL NOT NULL,
    measured_l1_m REAL, measured_l2_m REAL, measured_l3_m REAL,
    PRIMARY KEY (run_id, sequence)
) WITHOUT ROWID;
)sql"},
    // 2: the measured pose beside the measured lengths (streamers that run FK log it), events by time.
    Migration{R"sql(
ALTER TABLE samples ADD COLUMN measured_psi_rad REAL;
ALTER TABLE samples ADD COLUMN measured_theta_rad REAL;
ALTER TABLE samples ADD COLUMN measured_phi_rad REAL;
CREATE INDEX events_by_run ON events(run_id, t_s);
)sql"},
    // 3: what the device said of itself in each answer (its clock, state and latched fault bits).
    Migration{R"sql(
ALTER TABLE samples ADD COLUMN device_time_s REAL;
ALTER TABLE samples ADD COLUMN device_state TEXT;
ALTER TABLE samples ADD COLUMN device_fault_bits INTEGER;
)sql"},
    // 4: patient codes unique regardless of case (code_key and its unique index, filled by the program).
    Migration{R"sql(
ALTER TABLE patients ADD COLUMN code_key TEXT NOT NULL DEFAULT '';
)sql",
              fill_patient_code_keys},
    // 5: the foot each run was mirrored onto the platform for; runs logged before have none (their angles
    // were the plan's as written, kinematics/foot_side.hpp).
    Migration{R"sql(
ALTER TABLE runs ADD COLUMN foot_side TEXT CHECK (foot_side IN ('left', 'right'));
)sql"},
    // 6: clinician accounts, who made each plan, assessment and run (NULL before accounts, or without them),
    // and the append-only, hash-chained audit trail (docs/accounts-and-audit.md). name_key is the
    // case-folded name, unique, as patient codes are; the hashes and the chain are computed by the program.
    Migration{R"sql(
CREATE TABLE users (
    id INTEGER PRIMARY KEY,
    name TEXT NOT NULL,
    name_key TEXT NOT NULL UNIQUE,
    role TEXT NOT NULL CHECK (role IN ('therapist', 'admin')),
    password_hash TEXT NOT NULL,
    created_at TEXT NOT NULL,
    failed_logins INTEGER NOT NULL DEFAULT 0 CHECK (failed_logins >= 0),
    last_failure_at TEXT
);
ALTER TABLE plans ADD COLUMN user_id INTEGER REFERENCES users(id);
ALTER TABLE rom_assessments ADD COLUMN user_id INTEGER REFERENCES users(id);
ALTER TABLE runs ADD COLUMN user_id INTEGER REFERENCES users(id);
CREATE TABLE audit (
    id INTEGER PRIMARY KEY,
    at TEXT NOT NULL,
    user_name TEXT,
    action TEXT NOT NULL,
    patient_code TEXT,
    detail TEXT NOT NULL,
    previous_hash TEXT NOT NULL,
    hash TEXT NOT NULL
);
CREATE INDEX audit_by_patient ON audit(patient_code, id);
CREATE INDEX audit_by_user ON audit(user_name, id);
CREATE TRIGGER audit_refuses_update BEFORE UPDATE ON audit
BEGIN
    SELECT RAISE(ABORT, 'the audit trail is append-only: an entry cannot be changed');
END;
CREATE TRIGGER audit_refuses_delete BEFORE DELETE ON audit
BEGIN
    SELECT RAISE(ABORT, 'the audit trail is append-only: an entry cannot be deleted');
END;
)sql"},
    // 7: pain and outcomes: each run's pain before and after (NRS 0-10), the Pain button's events with the
    // foot's pose and the rating recorded for it, each patient's stop rule, and CAIT questionnaires (the
    // chosen statement of each item by position, and the total). Tables of their own, so that runs and
    // patients read as before.
    Migration{R"sql(
CREATE TABLE run_pain (
    run_id INTEGER PRIMARY KEY REFERENCES runs(id) ON DELETE CASCADE,
    pain_before INTEGER CHECK (pain_before BETWEEN 0 AND 10),
    pain_after INTEGER CHECK (pain_after BETWEEN 0 AND 10)
);
CREATE TABLE pain_events (
    id INTEGER PRIMARY KEY,
    run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
    t_s REAL NOT NULL,
    commanded_abduction_deg REAL NOT NULL,
    commanded_dorsiflexion_deg REAL NOT NULL,
    commanded_eversion_deg REAL NOT NULL,
    measured_abduction_deg REAL,
    measured_dorsiflexion_deg REAL,
    measured_eversion_deg REAL,
    rating INTEGER CHECK (rating BETWEEN 0 AND 10)
);
CREATE INDEX pain_events_by_run ON pain_events(run_id, t_s);
CREATE TABLE pain_stop_rules (
    patient_id INTEGER PRIMARY KEY REFERENCES patients(id) ON DELETE CASCADE,
    stop_at INTEGER NOT NULL CHECK (stop_at BETWEEN 1 AND 10)
);
CREATE TABLE cait_assessments (
    id INTEGER PRIMARY KEY,
    patient_id INTEGER NOT NULL REFERENCES patients(id) ON DELETE CASCADE,
    assessed_at TEXT NOT NULL,
    side TEXT NOT NULL CHECK (side IN ('left', 'right')),
    item1 INTEGER NOT NULL, item2 INTEGER NOT NULL, item3 INTEGER NOT NULL,
    item4 INTEGER NOT NULL, item5 INTEGER NOT NULL, item6 INTEGER NOT NULL,
    item7 INTEGER NOT NULL, item8 INTEGER NOT NULL, item9 INTEGER NOT NULL,
    score INTEGER NOT NULL CHECK (score BETWEEN 0 AND 30),
    notes TEXT NOT NULL DEFAULT ''
);
CREATE INDEX cait_assessments_by_patient ON cait_assessments(patient_id, assessed_at);
)sql"},
    // 8: jogs are runs of their own kind; an assessment says where its numbers came from (a goniometer, or
    // the platform's measured pose during a jog, at what speed, in which jog run). Everything before is a
    // plan's run and a manual assessment.
    {R"sql(
ALTER TABLE runs ADD COLUMN kind TEXT NOT NULL DEFAULT 'plan' CHECK (kind IN ('plan', 'jog'));
ALTER TABLE rom_assessments ADD COLUMN source TEXT NOT NULL DEFAULT 'manual'
    CHECK (source IN ('manual', 'device'));
ALTER TABLE rom_assessments ADD COLUMN jog_speed_deg_s REAL;
ALTER TABLE rom_assessments ADD COLUMN jog_run_id INTEGER REFERENCES runs(id);
)sql"},
    // 9: the patient's own height of the ankle's axis above the foot plate, metres (NULL: the device
    // profile's). Plans are checked for how far the ankle's axis moves with it.
    Migration{R"sql(
ALTER TABLE patients ADD COLUMN ankle_axis_height_m REAL
    CHECK (ankle_axis_height_m IS NULL OR (ankle_axis_height_m > 0 AND ankle_axis_height_m <= 0.3));
)sql"},
    // 10: an event as data beside its English message, so that the console words it in the clinician's
    // language (run_event_code.hpp): its code ('' for a free note) and its args, a JSON object of strings.
    Migration{R"sql(
ALTER TABLE events ADD COLUMN code TEXT NOT NULL DEFAULT '';
ALTER TABLE events ADD COLUMN args TEXT NOT NULL DEFAULT '{}';
)sql"},
    // 11: an account an admin disabled (its user left the clinic, or shares no more): when, in ISO 8601
    // UTC; NULL for one that may log in. Accounts are never deleted, since records name who made them.
    Migration{R"sql(
ALTER TABLE users ADD COLUMN disabled_at TEXT;
)sql"},
    // 12: the database's own id, which recovery files name so that a file is imported only into the
    // database it was written for, and whether its accounts still wait to be sealed into the audit trail
    // (docs/accounts-and-audit.md); the trail's entries by action, for an account's last seal at each login.
    Migration{R"sql(
CREATE TABLE talus_meta (
    key TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
CREATE INDEX audit_by_action ON audit(action, id);
)sql",
              fill_database_identity},
};

}  // namespace talus::sessions::detail
