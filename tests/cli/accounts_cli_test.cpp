// talus-cli users and audit, and the login every patient-data command needs once a database has users:
// refused without --user or with a wrong password (exit 2, nothing changed), slowed down across separate
// processes, never needed by the analysis commands or on a database without users.
#include <sqlite3.h>

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "support/store_fixtures.hpp"

namespace talus::testing {
namespace {

using nlohmann::json;

constexpr const char* kAdminPassword = "correct horse";
constexpr const char* kTherapistPassword = "battery staple";

/// talus-cli with TALUS_PASSWORD (and TALUS_NEW_PASSWORD) set for the child alone.
CliResult run_with(const std::vector<std::string>& words, const std::string& password,
                   const std::string& new_password = "") {
    setenv("TALUS_PASSWORD", password.c_str(), 1);
    if (!new_password.empty()) {
        setenv("TALUS_NEW_PASSWORD", new_password.c_str(), 1);
    }
    CliResult result = run_cli(words);
    unsetenv("TALUS_PASSWORD");
    unsetenv("TALUS_NEW_PASSWORD");
    return result;
}

std::vector<std::string> with_db(std::vector<std::string> words, const std::string& db) {
    words.push_back("--db");
    words.push_back(db);
    return words;
}

/// A clinic database with patient P-1, admin Ana and therapist Ben.
std::string clinic_with_users(const std::string& name) {
    const std::string db = write_temp_file(name, "");
    std::filesystem::remove(db);
    EXPECT_EQ(run_cli(with_db({"patients", "add", "--code", "P-1"}, db)).exit_status, 0);
    const CliResult admin =
        run_with(with_db({"users", "add", "--name", "Ana", "--role", "admin"}, db), kAdminPassword);
    EXPECT_EQ(admin.exit_status, 0) << admin.err;
    const CliResult therapist =
        run_with(with_db({"users", "add", "--name", "Ben", "--role", "therapist", "--user", "Ana"}, db),
                 kAdminPassword, kTherapistPassword);
    EXPECT_EQ(therapist.exit_status, 0) << therapist.err;
    return db;
}

TEST(AccountsCli, ADatabaseWithoutUsersNeedsNoLogin) {
    const std::string db = write_temp_file("no-users.sqlite", "");
    std::filesystem::remove(db);
    ASSERT_EQ(run_cli(with_db({"patients", "add", "--code", "P-1"}, db)).exit_status, 0);
    const CliResult list = run_cli(with_db({"patients", "list"}, db));
    ASSERT_EQ(list.exit_status, 0) << list.err;
    EXPECT_EQ(json::parse(list.out).size(), 1u);
    expect_bad_input(with_db({"patients", "list", "--user", "Ana"}, db), "has no users yet");
}

TEST(AccountsCli, TheFirstUserIsTheAdmin) {
    const std::string db = write_temp_file("first.sqlite", "");
    std::filesystem::remove(db);
    const CliResult therapist =
        run_with(with_db({"users", "add", "--name", "Ben", "--role", "therapist"}, db), kTherapistPassword);
    EXPECT_EQ(therapist.exit_status, 2);
    EXPECT_NE(therapist.err.find("first user of a database is its admin"), std::string::npos)
        << therapist.err;
    expect_bad_input(with_db({"users", "add", "--name", "Ana", "--role", "boss"}, db), "therapist or admin");
}

TEST(AccountsCli, PatientDataNeedsALoginOnceThereAreUsers) {
    const std::string db = clinic_with_users("login.sqlite");
    expect_bad_input(with_db({"patients", "list"}, db), "give --user NAME");
    expect_bad_input(with_db({"runs", "list"}, db), "give --user NAME");
    const CliResult wrong =
        run_with(with_db({"patients", "add", "--code", "P-2", "--user", "Ben"}, db), "guess");
    EXPECT_EQ(wrong.exit_status, 2);
    EXPECT_TRUE(wrong.out.empty());
    EXPECT_NE(wrong.err.find("wrong user name or password; nothing was changed"), std::string::npos)
        << wrong.err;
    const CliResult list = run_with(with_db({"patients", "list", "--user", "ben"}, db), kTherapistPassword);
    ASSERT_EQ(list.exit_status, 0) << list.err;
    EXPECT_EQ(json::parse(list.out).size(), 1u);  // P-2 was not added
    // Analysis commands need no login.
    EXPECT_EQ(run_cli({"ik", "--pose", "0,0,0.25,0,5,0"}).exit_status, 0);
}

TEST(AccountsCli, APasswordIsNotReadFromAPipe) {
    const std::string db = clinic_with_users("no-terminal.sqlite");
    expect_bad_input(with_db({"patients", "list", "--user", "Ben"}, db),
                     "set TALUS_PASSWORD or run talus-cli from a terminal");
}

TEST(AccountsCli, RepeatedFailuresSlowDownAcrossProcesses) {
    const std::string db = clinic_with_users("slow.sqlite");
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(run_with(with_db({"patients", "list", "--user", "Ben"}, db), "guess " + std::to_string(i))
                      .exit_status,
                  2);
    }
    const CliResult refused =
        run_with(with_db({"patients", "list", "--user", "Ben"}, db), kTherapistPassword);
    EXPECT_EQ(refused.exit_status, 2);
    EXPECT_NE(refused.err.find("3 failed logins in a row for 'Ben': wait"), std::string::npos) << refused.err;
    const CliResult users = run_with(with_db({"users", "list", "--user", "Ana"}, db), kAdminPassword);
    ASSERT_EQ(users.exit_status, 0) << users.err;
    const json listed = json::parse(users.out);
    ASSERT_EQ(listed.size(), 2u);
    EXPECT_EQ(listed[1]["name"], "Ben");
    EXPECT_EQ(listed[1]["failed_logins"], 3);
    EXPECT_EQ(users.out.find("argon2"), std::string::npos);  // the hash is never shown
}

TEST(AccountsCli, OnlyAnAdminAddsUsersOrChangesAnotherPassword) {
    const std::string db = clinic_with_users("admin-only.sqlite");
    const CliResult added =
        run_with(with_db({"users", "add", "--name", "Cai", "--role", "therapist", "--user", "Ben"}, db),
                 kTherapistPassword, "a third one");
    EXPECT_EQ(added.exit_status, 2);
    EXPECT_NE(added.err.find("only an admin may add users"), std::string::npos) << added.err;
    const CliResult other = run_with(with_db({"users", "passwd", "--name", "Ana", "--user", "Ben"}, db),
                                     kTherapistPassword, "taken over!");
    EXPECT_EQ(other.exit_status, 2);
    EXPECT_NE(other.err.find("only an admin"), std::string::npos) << other.err;
    const CliResult own = run_with(with_db({"users", "passwd", "--name", "Ben", "--user", "Ben"}, db),
                                   kTherapistPassword, "my new phrase");
    ASSERT_EQ(own.exit_status, 0) << own.err;
    EXPECT_EQ(run_with(with_db({"patients", "list", "--user", "Ben"}, db), "my new phrase").exit_status, 0);
}

TEST(AccountsCli, AnAdminDisablesEnablesAndChangesTheRoleOfAnotherAccount) {
    const std::string db = clinic_with_users("disable.sqlite");
    const auto as_ana = [&](std::vector<std::string> words) {
        words.insert(words.end(), {"--user", "Ana"});
        return run_with(with_db(words, db), kAdminPassword);
    };
    const CliResult disabled = as_ana({"users", "disable", "--name", "Ben"});
    ASSERT_EQ(disabled.exit_status, 0) << disabled.err;
    EXPECT_FALSE(json::parse(disabled.out)["may_log_in"].get<bool>());
    EXPECT_TRUE(json::parse(disabled.out)["disabled_at"].is_string());
    const CliResult refused =
        run_with(with_db({"patients", "list", "--user", "Ben"}, db), kTherapistPassword);
    EXPECT_EQ(refused.exit_status, 2);
    EXPECT_NE(refused.err.find("the account 'Ben' was disabled by an admin"), std::string::npos)
        << refused.err;
    EXPECT_EQ(refused.out, "");
    // Nobody takes away their own account or role, and the last admin stays one.
    const CliResult own = as_ana({"users", "disable", "--name", "Ana"});
    EXPECT_EQ(own.exit_status, 2);
    EXPECT_NE(own.err.find("changed by another admin"), std::string::npos) << own.err;
    EXPECT_EQ(as_ana({"users", "role", "--name", "Ana", "--role", "therapist"}).exit_status, 2);
    const CliResult unknown = as_ana({"users", "enable", "--name", "Nobody"});
    EXPECT_EQ(unknown.exit_status, 2);
    EXPECT_NE(unknown.err.find("no user named 'Nobody'"), std::string::npos) << unknown.err;
    const CliResult bad_role = as_ana({"users", "role", "--name", "Ben", "--role", "boss"});
    EXPECT_EQ(bad_role.exit_status, 2);
    EXPECT_NE(bad_role.err.find("--role must be therapist or admin, got 'boss'"), std::string::npos)
        << bad_role.err;

    ASSERT_EQ(as_ana({"users", "enable", "--name", "Ben"}).exit_status, 0);
    const CliResult promoted = as_ana({"users", "role", "--name", "Ben", "--role", "admin"});
    ASSERT_EQ(promoted.exit_status, 0) << promoted.err;
    EXPECT_EQ(json::parse(promoted.out)["role"], "admin");
    // Ben, an admin now, may take Ana's admin role away; then Ana manages nobody.
    const CliResult demoted =
        run_with(with_db({"users", "role", "--name", "Ana", "--role", "therapist", "--user", "Ben"}, db),
                 kTherapistPassword);
    ASSERT_EQ(demoted.exit_status, 0) << demoted.err;
    const CliResult not_admin = as_ana({"users", "disable", "--name", "Ben"});
    EXPECT_EQ(not_admin.exit_status, 2);
    EXPECT_NE(not_admin.err.find("only an admin may disable an account ('Ana' is a therapist)"),
              std::string::npos)
        << not_admin.err;
    const CliResult trail =
        run_with(with_db({"audit", "list", "--user", "Ben", "--as", "Ben"}, db), kTherapistPassword);
    ASSERT_EQ(trail.exit_status, 0) << trail.err;
    EXPECT_NE(trail.out.find("user_role_changed"), std::string::npos) << trail.out;
    EXPECT_NE(trail.out.find("Ana: admin -> therapist"), std::string::npos) << trail.out;
    EXPECT_EQ(run_with(with_db({"audit", "verify", "--as", "Ben"}, db), kTherapistPassword).exit_status, 0);
}

TEST(AccountsCli, AuditListAndVerifyFindAnEditedEntry) {
    const std::string db = clinic_with_users("audit.sqlite");
    ASSERT_EQ(run_with(with_db({"patients", "assess", "--code", "P-1", "--rom", "-10,10,-10,10,-5,5",
                                "--user", "Ben"},
                               db),
                       kTherapistPassword)
                  .exit_status,
              0);
    ASSERT_EQ(
        run_with(with_db({"patients", "progress", "--code", "P-1", "--user", "Ben"}, db), kTherapistPassword)
            .exit_status,
        0);
    const CliResult mine =
        run_with(with_db({"audit", "list", "--user", "ben", "--as", "Ana"}, db), kAdminPassword);
    ASSERT_EQ(mine.exit_status, 0) << mine.err;
    std::vector<std::string> actions;
    for (const json& entry : json::parse(mine.out)) {
        actions.push_back(entry["action"]);
        EXPECT_EQ(entry["user"], "Ben");
    }
    EXPECT_EQ(actions, (std::vector<std::string>{"login", "assessment_added", "login", "patient_read"}));
    const CliResult patient =
        run_with(with_db({"audit", "list", "--patient", "P-1", "--as", "Ana"}, db), kAdminPassword);
    ASSERT_EQ(patient.exit_status, 0) << patient.err;
    EXPECT_EQ(json::parse(patient.out).size(), 3u);  // added, assessed, read
    expect_bad_input(with_db({"audit", "list", "--as", "Ben"}, db), "TALUS_PASSWORD");
    const CliResult therapist = run_with(with_db({"audit", "verify", "--as", "Ben"}, db), kTherapistPassword);
    EXPECT_EQ(therapist.exit_status, 2);
    EXPECT_NE(therapist.err.find("only an admin may read the audit trail"), std::string::npos);

    const CliResult intact = run_with(with_db({"audit", "verify", "--as", "Ana"}, db), kAdminPassword);
    ASSERT_EQ(intact.exit_status, 0) << intact.err;
    EXPECT_TRUE(json::parse(intact.out)["intact"].get<bool>());

    // The trail's end, kept elsewhere; entries cut off after it are then seen.
    const CliResult head = run_with(with_db({"audit", "head", "--as", "Ana"}, db), kAdminPassword);
    ASSERT_EQ(head.exit_status, 0) << head.err;
    const std::string anchor = json::parse(head.out)["anchor"];
    const CliResult anchored =
        run_with(with_db({"audit", "verify", "--anchor", anchor, "--as", "Ana"}, db), kAdminPassword);
    ASSERT_EQ(anchored.exit_status, 0) << anchored.err;
    EXPECT_EQ(json::parse(anchored.out)["anchors_checked"], 1);
    expect_bad_input(with_db({"audit", "verify", "--anchor", "12:zz", "--as", "Ana"}, db), "hex digits");
    {
        sqlite3* raw = nullptr;
        ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
        // The anchored entry (the head command's own login), the one before it and every one after it: what
        // is left is an intact, shorter chain, which this check's login then extends by one.
        const std::string cut = "DROP TRIGGER audit_refuses_delete; DELETE FROM audit WHERE id >= " +
                                std::to_string(json::parse(head.out)["id"].get<std::int64_t>() - 1);
        ASSERT_EQ(sqlite3_exec(raw, cut.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
        sqlite3_close(raw);
    }
    const CliResult cut_off =
        run_with(with_db({"audit", "verify", "--anchor", anchor, "--as", "Ana"}, db), kAdminPassword);
    EXPECT_EQ(cut_off.exit_status, 1) << cut_off.err;
    EXPECT_NE(cut_off.err.find("entries were cut off its end"), std::string::npos) << cut_off.err;
    // Without the anchor the shorter chain looks intact, but the trigger dropped to cut it is said.
    const CliResult unanchored = run_with(with_db({"audit", "verify", "--as", "Ana"}, db), kAdminPassword);
    EXPECT_EQ(unanchored.exit_status, 1) << unanchored.err;
    const json unanchored_verdict = json::parse(unanchored.out);
    EXPECT_FALSE(unanchored_verdict.contains("first_broken_id")) << "the chain itself is intact";
    ASSERT_EQ(unanchored_verdict["append_only"].size(), 1u);
    EXPECT_NE(unanchored.err.find("is not append-only: the trigger audit_refuses_delete is missing"),
              std::string::npos)
        << unanchored.err;

    // An attacker with the file: the triggers dropped, the assessment's entry made to name another user.
    sqlite3* raw = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
    ASSERT_EQ(
        sqlite3_exec(raw,
                     "DROP TRIGGER audit_refuses_update; UPDATE audit SET user_name = 'Ana' WHERE action = "
                     "'assessment_added'",
                     nullptr, nullptr, nullptr),
        SQLITE_OK);
    sqlite3_close(raw);
    const CliResult broken = run_with(with_db({"audit", "verify", "--as", "Ana"}, db), kAdminPassword);
    EXPECT_EQ(broken.exit_status, 1);
    const json verdict = json::parse(broken.out);
    EXPECT_FALSE(verdict["intact"].get<bool>());
    const json assessed = json::parse(
        run_with(with_db({"audit", "list", "--user", "Ana", "--as", "Ana"}, db), kAdminPassword).out);
    std::int64_t edited_id = 0;
    for (const json& entry : assessed) {
        if (entry["action"] == "assessment_added") {
            edited_id = entry["id"];
        }
    }
    EXPECT_EQ(verdict["first_broken_id"], edited_id);
    EXPECT_NE(broken.err.find("broken at entry " + std::to_string(edited_id)), std::string::npos)
        << broken.err;
}

TEST(AccountsCli, DbCheckAndAuditVerifyNameAnAccountEditedAndATriggerDropped) {
    const std::string db = clinic_with_users("tampered.sqlite");
    const CliResult clean = run_cli({"db", "check", "--db", db});
    ASSERT_EQ(clean.exit_status, 0) << clean.err;
    EXPECT_TRUE(json::parse(clean.out)["audit"].empty());

    execute_sql(db, "UPDATE users SET role = 'admin' WHERE name = 'Ben'");
    const std::string named = "user 'Ben' (id 2) is not as the audit trail last recorded it";
    const CliResult checked = run_cli({"db", "check", "--db", db});
    EXPECT_EQ(checked.exit_status, 1) << checked.err;
    EXPECT_NE(checked.err.find(named), std::string::npos) << checked.err;
    const CliResult verified = run_with(with_db({"audit", "verify", "--as", "Ana"}, db), kAdminPassword);
    EXPECT_EQ(verified.exit_status, 1) << verified.err;
    const json verdict = json::parse(verified.out);
    EXPECT_FALSE(verdict["intact"].get<bool>());
    ASSERT_EQ(verdict["accounts"].size(), 1u);
    EXPECT_NE(verdict["accounts"][0].get<std::string>().find(named), std::string::npos);
    const CliResult ben = run_with(with_db({"patients", "list", "--user", "Ben"}, db), kTherapistPassword);
    EXPECT_EQ(ben.exit_status, 2);
    EXPECT_NE(ben.err.find("the login is refused"), std::string::npos) << ben.err;

    execute_sql(db, "DROP TRIGGER audit_refuses_update");
    const CliResult dropped = run_cli({"db", "check", "--db", db});
    EXPECT_EQ(dropped.exit_status, 1);
    EXPECT_NE(dropped.err.find("the trigger audit_refuses_update is missing"), std::string::npos)
        << dropped.err;
    EXPECT_EQ(json::parse(dropped.out)["audit"].size(), 2u);
}

TEST(AccountsCli, ADatabaseWhoseUsersWereDeletedIsRefusedNotOpenedWithoutALogin) {
    const std::string db = clinic_with_users("users-deleted.sqlite");
    execute_sql(db, "DELETE FROM users");
    expect_bad_input(with_db({"patients", "list"}, db), "they were deleted outside talus");
    const CliResult checked = run_cli({"db", "check", "--db", db});
    EXPECT_EQ(checked.exit_status, 1);
    EXPECT_NE(checked.err.find("the users table has none"), std::string::npos) << checked.err;
}

TEST(AccountsCli, RunsListAndProgressNameWhoDidIt) {
    const std::string db = write_temp_file("who.sqlite", "");
    std::filesystem::remove(db);
    database_with_finished_run(std::filesystem::path(db), "P-9", 20);
    const CliResult before = run_cli(with_db({"runs", "list"}, db));
    ASSERT_EQ(before.exit_status, 0) << before.err;
    EXPECT_TRUE(json::parse(before.out)[0]["user"].is_null());
    ASSERT_EQ(run_with(with_db({"users", "add", "--name", "Ana", "--role", "admin"}, db), kAdminPassword)
                  .exit_status,
              0);
    ASSERT_EQ(run_with(with_db({"patients", "assess", "--code", "P-9", "--rom", "-10,10,-10,10,-5,5",
                                "--user", "Ana"},
                               db),
                       kAdminPassword)
                  .exit_status,
              0);
    const CliResult progress =
        run_with(with_db({"patients", "progress", "--code", "P-9", "--user", "Ana"}, db), kAdminPassword);
    ASSERT_EQ(progress.exit_status, 0) << progress.err;
    const json out = json::parse(progress.out);
    EXPECT_EQ(out["assessments"][0]["assessed_by"], "Ana");
    EXPECT_TRUE(out["runs"][0]["user"].is_null());  // run before accounts
}

}  // namespace
}  // namespace talus::testing
