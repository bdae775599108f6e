// The audit trail: every change and login leaves a chained entry, the table refuses UPDATE and DELETE,
// and an entry edited with the triggers dropped (as an attacker with the file would) is found by the check.
// Who did it: plans, assessments and runs carry the user logged in on the connection.
#include "talus/clinic/audit_trail.hpp"

#include <gtest/gtest.h>

#include "support/clinic_scratch.hpp"
#include "support/plans.hpp"
#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/clinic/accounts.hpp"
#include "talus/clinic/clinic.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/sessions/plan_json.hpp"

namespace talus::clinic {
namespace {

sessions::NewPatient patient_coded(const std::string& code) {
    sessions::NewPatient patient;
    patient.code = code;
    return patient;
}
sessions::AuditFilter about_patient(const std::string& code) {
    sessions::AuditFilter filter;
    filter.patient_code = code;
    return filter;
}
sessions::AuditFilter by_user(const std::string& name) {
    sessions::AuditFilter filter;
    filter.user_name = name;
    return filter;
}

using sessions::AuditEntry;
using sessions::SessionStore;
using sessions::UserRole;

constexpr const char* kPassword = "correct horse";

std::vector<std::string> actions_of(const std::vector<AuditEntry>& entries) {
    std::vector<std::string> actions;
    for (const AuditEntry& entry : entries) {
        actions.push_back(entry.action);
    }
    return actions;
}

using testing::sql_error;

class AuditTrailOnBothBackends : public testing::StoreBackendTest {
  protected:
    /// SQLite drops a trigger by name, PostgreSQL by name on its table.
    std::string drop_trigger(const std::string& name) const {
        return "DROP TRIGGER " + name +
               (backend() == sessions::StoreBackend::kPostgres ? " ON audit; " : "; ");
    }
};
class WhoDidItOnBothBackends : public testing::StoreBackendTest {};

/// A clinic with an admin logged in who added a patient, assessed them, saved a plan and ran it.
sessions::StoreLocation audited_clinic(const sessions::StoreLocation& file) {
    SessionStore store(file);
    seal_audit_trail(store);
    Accounts accounts(store);
    accounts.add_user("Ana", UserRole::kAdmin, kPassword, std::nullopt);
    accounts.log_in("Ana", kPassword);
    const auto patient = store.add_patient(patient_coded("P-7"));
    store.add_assessment(patient.id, {{-10, 10}, {-10, 15}, {-5, 5}}, "week 1");
    const sessions::SessionPlan plan = testing::gentle_plan(1);
    const auto saved = store.save_plan(plan, patient.id);
    const auto run = store.begin_run({patient.id, saved.id, sessions::plan_to_json(plan), "{}", "sim"});
    store.finish_run(run.id, sessions::RunOutcome::kCompleted);
    store.record_audit({"patient_read", "P-7", "replay of run " + std::to_string(run.id)});
    return file;
}

TEST_P(AuditTrailOnBothBackends, EveryChangeAndLoginLeavesAChainedEntry) {
    const auto file = audited_clinic(fresh_location("chain.sqlite"));
    const SessionStore store(file);
    const auto entries = store.audit_entries();
    EXPECT_EQ(actions_of(entries),
              (std::vector<std::string>{"user_added", "account_sealed", "login", "patient_added",
                                        "assessment_added", "plan_saved", "run_started", "run_finished",
                                        "patient_read"}));
    EXPECT_EQ(entries.front().previous_hash, sessions::kAuditGenesisHash);
    EXPECT_TRUE(entries[1].detail.starts_with("user 1: ")) << entries[1].detail;
    EXPECT_TRUE(entries[1].detail.ends_with(" (Ana, admin, may log in)")) << entries[1].detail;
    for (std::size_t i = 1; i < entries.size(); ++i) {
        EXPECT_EQ(entries[i].previous_hash, entries[i - 1].hash);
        if (i >= 2) {
            EXPECT_EQ(entries[i].user_name, std::optional<std::string>("Ana"));
        }
    }
    EXPECT_EQ(entries[7].detail, "run 1: completed");
    EXPECT_EQ(entries[7].patient_code, std::optional<std::string>("P-7"));
    const AuditVerdict verdict = verify_audit_trail(entries);
    EXPECT_TRUE(verdict.intact()) << verdict.reason;
    EXPECT_EQ(verdict.entries, 9);
    EXPECT_EQ(store.audit_entries(about_patient("P-7")).size(), 6u);
    EXPECT_EQ(store.audit_entries(by_user("Nobody")).size(), 0u);
}

TEST(AuditTrail, TheCanonicalFormIsLengthPrefixedAndHoldsThePreviousHash) {
    AuditEntry entry{1,      "2026-12-17T14:00:00Z",      "Ana", "login", std::nullopt,
                     "a\nb", sessions::kAuditGenesisHash, ""};
    EXPECT_EQ(audit_canonical_form(entry),
              "talus-audit-1\n1:1\n20:2026-12-17T14:00:00Z\n3:Ana\n5:login\n-\n3:a\nb\n64:" +
                  sessions::kAuditGenesisHash + "\n");
    const std::string hash = audit_hash(entry);
    EXPECT_EQ(hash.size(), 64u);
    entry.previous_hash[0] = '1';
    EXPECT_NE(audit_hash(entry), hash);
}

TEST_P(AuditTrailOnBothBackends, TheTableRefusesUpdateAndDelete) {
    const auto file = audited_clinic(fresh_location("append-only.sqlite"));
    EXPECT_NE(
        sql_error(file, "UPDATE audit SET detail = 'nothing happened' WHERE id = 3").find("append-only"),
        std::string::npos);
    EXPECT_NE(sql_error(file, "DELETE FROM audit WHERE id = 3").find("append-only"), std::string::npos);
    if (backend() == sessions::StoreBackend::kPostgres) {
        EXPECT_NE(sql_error(file, "TRUNCATE audit").find("append-only"), std::string::npos);
    }
    const SessionStore store(file);
    EXPECT_TRUE(verify_audit_trail(store.audit_entries()).intact());
}

TEST_P(AuditTrailOnBothBackends, AnEntryEditedWithTheTriggersDroppedIsNamed) {
    const auto file = audited_clinic(fresh_location("edited.sqlite"));
    ASSERT_EQ(sql_error(file, drop_trigger("audit_refuses_update") +
                                  "UPDATE audit SET patient_code = 'P-8' WHERE id = 4"),
              "");
    const SessionStore store(file);
    const AuditVerdict verdict = verify_audit_trail(store.audit_entries());
    EXPECT_FALSE(verdict.intact());
    EXPECT_EQ(verdict.first_broken_id, std::optional<std::int64_t>(4));
    EXPECT_NE(verdict.reason.find("hash does not match"), std::string::npos) << verdict.reason;
}

TEST_P(AuditTrailOnBothBackends, ATriggerDroppedOrMadeHarmlessIsNamed) {
    const auto location = audited_clinic(fresh_location("guard.sqlite"));
    EXPECT_TRUE(SessionStore(location).audit_guard_problems().empty());
    ASSERT_EQ(sql_error(location, drop_trigger("audit_refuses_delete")), "");
    std::vector<std::string> problems = SessionStore(location).audit_guard_problems();
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].find("the trigger audit_refuses_delete is missing"), std::string::npos)
        << problems[0];
    // The other kept by name but made to let changes through.
    const bool sqlite = backend() == sessions::StoreBackend::kSqlite;
    ASSERT_EQ(sql_error(location, sqlite ? "DROP TRIGGER audit_refuses_update; CREATE TRIGGER "
                                           "audit_refuses_update BEFORE UPDATE ON audit BEGIN SELECT 1; END;"
                                         : "ALTER TABLE audit DISABLE TRIGGER audit_refuses_update"),
              "");
    problems = SessionStore(location).audit_guard_problems();
    ASSERT_EQ(problems.size(), 2u);
    EXPECT_NE(problems[0].find(sqlite ? "the trigger audit_refuses_update does not refuse updates"
                                      : "the trigger audit_refuses_update is disabled"),
              std::string::npos)
        << problems[0];
    EXPECT_NE(problems[1].find("audit_refuses_delete is missing"), std::string::npos) << problems[1];
}

TEST_P(AuditTrailOnBothBackends, AnEntryDeletedOrReSealedIsNamed) {
    const auto deleted = audited_clinic(fresh_location("deleted.sqlite"));
    ASSERT_EQ(sql_error(deleted, drop_trigger("audit_refuses_delete") + "DELETE FROM audit WHERE id = 5"),
              "");
    EXPECT_EQ(verify_audit_trail(SessionStore(deleted).audit_entries()).first_broken_id,
              std::optional<std::int64_t>(6));
    // An attacker who re-hashes the entry they changed still breaks the link of the one after it.
    const auto resealed = audited_clinic(fresh_location("resealed.sqlite"));
    AuditEntry changed = SessionStore(resealed).audit_entries()[3];
    changed.detail = "nothing";
    const std::string new_hash = audit_hash(changed);
    ASSERT_EQ(sql_error(resealed, drop_trigger("audit_refuses_update") +
                                      "UPDATE audit SET detail = 'nothing', hash = '" + new_hash +
                                      "' WHERE id = 4"),
              "");
    const AuditVerdict verdict = verify_audit_trail(SessionStore(resealed).audit_entries());
    EXPECT_EQ(verdict.first_broken_id, std::optional<std::int64_t>(5));
    EXPECT_NE(verdict.reason.find("does not hold the hash"), std::string::npos) << verdict.reason;
}

TEST_P(AuditTrailOnBothBackends, EntriesCutOffTheEndAreSeenOnlyAgainstAnAnchorKeptElsewhere) {
    const auto cut = audited_clinic(fresh_location("cut.sqlite"));
    const std::optional<AuditEntry> end = SessionStore(cut).last_audit_entry();
    ASSERT_TRUE(end);
    const AuditAnchor anchor = audit_anchor_of(*end);
    const AuditAnchor as_printed = audit_anchor_of(*end, kShortestAnchorHash);
    EXPECT_EQ(as_printed.hash.size(), kShortestAnchorHash);
    EXPECT_TRUE(verify_audit_trail(SessionStore(cut).audit_entries(), {anchor, as_printed}).intact());
    ASSERT_EQ(sql_error(cut, drop_trigger("audit_refuses_delete") +
                                 "DELETE FROM audit WHERE id >= " + std::to_string(end->id - 1)),
              "");
    const auto entries = SessionStore(cut).audit_entries();
    EXPECT_TRUE(verify_audit_trail(entries).intact())
        << "the shorter chain is intact: the chain alone cannot tell";
    const AuditVerdict verdict = verify_audit_trail(entries, {as_printed});
    EXPECT_EQ(verdict.first_broken_id, std::optional<std::int64_t>(end->id));
    EXPECT_NE(verdict.reason.find("ends at entry " + std::to_string(end->id - 2) +
                                  ": entries were cut off its end"),
              std::string::npos)
        << verdict.reason;
    // An anchor whose entry is there with another hash: the trail was rewritten from it on.
    AuditAnchor other = audit_anchor_of(entries.back());
    other.hash = std::string(64, 'a');
    EXPECT_NE(verify_audit_trail(entries, {other}).reason.find("rewritten"), std::string::npos);
}

TEST(AuditAnchor, IsReadBackFromItsTextAndAnythingElseIsRefusedWithWhy) {
    std::string why_not;
    const std::string hash(64, 'c');
    EXPECT_EQ(parse_audit_anchor("12:" + hash, why_not), (AuditAnchor{12, hash}));
    EXPECT_EQ(audit_anchor_text(AuditAnchor{12, hash}), "12:" + hash);
    EXPECT_EQ(parse_audit_anchor("3:0123456789abcdef", why_not), (AuditAnchor{3, "0123456789abcdef"}));
    for (const std::string& bad :
         {std::string("12"), "x:" + hash, "0:" + hash, "-1:" + hash, "12:" + hash + "0",
          std::string("12:0123456789abcde"), "12:" + std::string(64, 'C'), "99999999999999999999:" + hash}) {
        EXPECT_FALSE(parse_audit_anchor(bad, why_not)) << bad;
        EXPECT_FALSE(why_not.empty()) << bad;
    }
}

TEST_P(WhoDidItOnBothBackends, PlansAssessmentsAndRunsCarryTheLoggedInUser) {
    const auto file = audited_clinic(fresh_location("who.sqlite"));
    const SessionStore store(file);
    const auto patient = *store.patient_by_code("P-7");
    EXPECT_EQ(store.latest_assessment(patient.id)->assessed_by, std::optional<std::string>("Ana"));
    EXPECT_EQ(store.plans(patient.id).front().saved_by, std::optional<std::string>("Ana"));
    EXPECT_EQ(store.runs(patient.id).front().user_name, std::optional<std::string>("Ana"));
    EXPECT_EQ(store.achieved_ranges(patient.id).front().user_name, std::optional<std::string>("Ana"));
}

TEST_P(WhoDidItOnBothBackends, NoUserOnADatabaseWithoutAccounts) {
    const auto file = fresh_location("nobody.sqlite");
    SessionStore store(file);
    const auto patient = store.add_patient(patient_coded("P-1"));
    const auto assessment = store.add_assessment(patient.id, {{-10, 10}, {-10, 15}, {-5, 5}});
    EXPECT_FALSE(assessment.assessed_by);
    const sessions::SessionPlan plan = testing::gentle_plan(1);
    const auto run = store.begin_run({patient.id, std::nullopt, sessions::plan_to_json(plan), "{}", "sim"});
    EXPECT_FALSE(run.user_name);
    EXPECT_TRUE(store.audit_entries().empty());  // no seal: nothing is audited, as before accounts
}

TEST(AuditTrail, TheConsoleRecordsAPatientSelectedAndAProfileChanged) {
    testing::ScratchClinic scratch("CLIN-0042");
    RunService runs;
    Clinic clinic{runs};
    ASSERT_EQ(clinic.open_database(scratch.database_path()), QString());
    clinic.select_patient(scratch.patient().id);
    clinic.select_patient(scratch.patient().id);  // the same patient again is no second read
    const auto entries = clinic.store()->audit_entries(about_patient("CLIN-0042"));
    ASSERT_EQ(entries.size(), 1u);
    EXPECT_EQ(entries[0].action, "patient_read");
    EXPECT_EQ(entries[0].detail, "selected in the console");
    kinematics::DeviceProfile looser = clinic.profile();
    looser.name = "looser";
    ASSERT_EQ(clinic.set_profile(looser), QString());
    const auto all = clinic.store()->audit_entries();
    EXPECT_EQ(all.back().action, "profile_changed");
    EXPECT_NE(all.back().detail.find("looser"), std::string::npos);
    EXPECT_TRUE(verify_audit_trail(all).intact());
}

// The program's own role (not the superuser the tests otherwise connect as) may only insert into the audit
// trail: with the triggers gone it still cannot change, delete or truncate an entry.
TEST(AuditTrailOnPostgres, TheProgramsRoleMayOnlyInsertEvenWithTheTriggersDropped) {
    const auto location = audited_clinic(testing::fresh_postgres_location_as("talus_clinic", "clinic-pw"));
    ASSERT_EQ(
        sql_error(location,
                  "DROP TRIGGER audit_refuses_update ON audit; DROP TRIGGER audit_refuses_delete ON audit; "
                  "DROP TRIGGER audit_refuses_truncate ON audit"),
        "");
    for (const char* change : {"UPDATE audit SET detail = 'nothing happened' WHERE id = 3",
                               "DELETE FROM audit WHERE id = 3", "TRUNCATE audit"}) {
        const std::string error = sql_error(location, change);
        EXPECT_NE(error.find("permission denied"), std::string::npos) << change << ": " << error;
    }
    const SessionStore store(location);
    EXPECT_EQ(store.audit_entries().size(), 9u);
    EXPECT_TRUE(verify_audit_trail(store.audit_entries()).intact());
}

TALUS_ON_BOTH_BACKENDS(AuditTrailOnBothBackends);
TALUS_ON_BOTH_BACKENDS(WhoDidItOnBothBackends);

}  // namespace
}  // namespace talus::clinic
