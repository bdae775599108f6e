// Accounts over the store: the first user is the admin, only an admin adds users, passwords are kept as
// Argon2id hashes, a wrong password changes nothing, and failures slow logins down across connections
// (separate processes each open their own).
#include "talus/clinic/accounts.hpp"

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <thread>

#include <gtest/gtest.h>

#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/clinic/audit_trail.hpp"
#include "talus/clinic/password_hash.hpp"

namespace talus::clinic {
namespace {

using sessions::SessionStore;
using sessions::UserRole;
using namespace std::chrono_literals;

constexpr const char* kAdminPassword = "correct horse";
constexpr const char* kTherapistPassword = "battery staple";

struct SealedStore {
    explicit SealedStore(const sessions::StoreLocation& location) : store(location) {
        seal_audit_trail(store);
    }
    SessionStore store;
    Accounts accounts{store};
};

std::string message_of(const std::function<void()>& action) {
    try {
        action();
    } catch (const std::exception& error) {
        return error.what();
    }
    return "(nothing was thrown)";
}

TEST(Accounts, TheFirstUserMustBeTheAdmin) {
    SealedStore clinic(testing::temp_path("first-user.sqlite"));
    EXPECT_FALSE(clinic.accounts.required());
    const std::string refusal = message_of(
        [&] { clinic.accounts.add_user("ben", UserRole::kTherapist, kTherapistPassword, std::nullopt); });
    EXPECT_NE(refusal.find("first user of a database is its admin"), std::string::npos) << refusal;
    EXPECT_EQ(clinic.store.user_count(), 0);
    const auto admin = clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
    EXPECT_EQ(admin.role, UserRole::kAdmin);
    EXPECT_TRUE(clinic.accounts.required());
}

TEST(Accounts, OnlyAnAdminAddsUsersAndNamesAreUniqueRegardlessOfCase) {
    SealedStore clinic(testing::temp_path("only-admin.sqlite"));
    const auto admin = clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
    EXPECT_NE(message_of([&] {
                  clinic.accounts.add_user("ben", UserRole::kTherapist, kTherapistPassword, std::nullopt);
              }).find("only an admin may add users"),
              std::string::npos);
    const auto therapist = clinic.accounts.add_user("Ben", UserRole::kTherapist, kTherapistPassword, admin);
    EXPECT_NE(message_of([&] {
                  clinic.accounts.add_user("Cai", UserRole::kTherapist, kTherapistPassword, therapist);
              }).find("'Ben' is a therapist"),
              std::string::npos);
    EXPECT_NE(message_of([&] {
                  clinic.accounts.add_user("ANA", UserRole::kTherapist, kTherapistPassword, admin);
              }).find("already exists"),
              std::string::npos);
    EXPECT_NE(message_of([&] {
                  clinic.accounts.add_user("Cai", UserRole::kTherapist, "short", admin);
              }).find("at least 8 characters"),
              std::string::npos);
    EXPECT_EQ(clinic.store.user_count(), 2);
    ASSERT_TRUE(clinic.store.user_by_name("ben"));
    EXPECT_EQ(clinic.store.user_by_name("ben")->name, "Ben");
}

TEST(Accounts, PasswordsAreKeptAsArgon2idHashesNeverInClear) {
    const auto file = testing::temp_path("hashes.sqlite");
    {
        SealedStore clinic(file);
        clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
        const auto stored = clinic.store.user_by_name("Ana");
        ASSERT_TRUE(stored);
        EXPECT_EQ(stored->password_hash.rfind("$argon2id$", 0), 0u) << stored->password_hash;
        EXPECT_TRUE(password_matches(stored->password_hash, kAdminPassword));
        EXPECT_FALSE(password_matches(stored->password_hash, "correct horsE"));
        // The same password twice gives two hashes: each has its own salt.
        EXPECT_NE(hash_password(kAdminPassword), hash_password(kAdminPassword));
    }
    const std::string bytes = testing::file_bytes(file) + testing::file_bytes(file.string() + "-wal");
    EXPECT_EQ(bytes.find(kAdminPassword), std::string::npos);
}

TEST(Accounts, AWrongPasswordChangesNothingButTheFailureCount) {
    SealedStore clinic(testing::temp_path("wrong-password.sqlite"));
    clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
    const auto before = *clinic.store.user_by_name("Ana");
    EXPECT_NE(message_of([&] { clinic.accounts.log_in("Ana", "not the password"); }).find("wrong user name"),
              std::string::npos);
    EXPECT_NE(message_of([&] { clinic.accounts.log_in("Nobody", kAdminPassword); }).find("wrong user name"),
              std::string::npos);
    EXPECT_FALSE(clinic.store.acting_user());
    const auto after = *clinic.store.user_by_name("Ana");
    EXPECT_EQ(after.password_hash, before.password_hash);
    EXPECT_EQ(after.failed_logins, 1);
    EXPECT_TRUE(after.last_failure_at);
    const auto user = clinic.accounts.log_in("ana", kAdminPassword);
    EXPECT_EQ(user.name, "Ana");
    ASSERT_TRUE(clinic.store.acting_user());
    EXPECT_EQ(clinic.store.user_by_name("Ana")->failed_logins, 0);
}

TEST(Accounts, TheDelayDoublesAfterThreeFailuresUpToItsCap) {
    EXPECT_EQ(login_delay(0), 0s);
    EXPECT_EQ(login_delay(2), 0s);
    EXPECT_EQ(login_delay(3), 5s);
    EXPECT_EQ(login_delay(4), 10s);
    EXPECT_EQ(login_delay(5), 20s);
    EXPECT_EQ(login_delay(9), 300s);
    EXPECT_EQ(login_delay(1000), 300s);
}

TEST(Accounts, RepeatedFailuresSlowLoginsDownEvenOnAnotherConnection) {
    const auto file = testing::temp_path("slowdown.sqlite");
    const auto t0 = parse_iso8601_utc("2026-12-17T10:00:00Z").value();
    {
        SealedStore clinic(file);
        clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
        for (int i = 0; i < 3; ++i) {
            EXPECT_THROW(clinic.accounts.log_in("Ana", "guess number " + std::to_string(i), t0),
                         AccountError);
        }
    }
    // Another process: a connection of its own, the count read from the file.
    SealedStore later(file);
    const std::string refusal = message_of([&] { later.accounts.log_in("Ana", kAdminPassword, t0 + 2s); });
    EXPECT_NE(refusal.find("3 failed logins in a row for 'Ana': wait 3 s"), std::string::npos) << refusal;
    EXPECT_NE(refusal.find("the password was not checked"), std::string::npos) << refusal;
    EXPECT_FALSE(later.store.acting_user());
    // A refused attempt is no failure: the wait after the last failure is unchanged.
    EXPECT_EQ(later.store.user_by_name("Ana")->failed_logins, 3);
    EXPECT_THROW(later.accounts.log_in("Ana", "guess number 3", t0 + 5s), AccountError);
    const std::string longer = message_of([&] { later.accounts.log_in("Ana", kAdminPassword, t0 + 6s); });
    EXPECT_NE(longer.find("4 failed logins in a row for 'Ana': wait 9 s"), std::string::npos) << longer;
    EXPECT_EQ(later.accounts.log_in("Ana", kAdminPassword, t0 + 15s).name, "Ana");
    EXPECT_EQ(later.store.user_by_name("Ana")->failed_logins, 0);
}

TEST(Accounts, ATherapistChangesOnlyTheirOwnPassword) {
    SealedStore clinic(testing::temp_path("passwd.sqlite"));
    const auto admin = clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
    const auto therapist = clinic.accounts.add_user("Ben", UserRole::kTherapist, kTherapistPassword, admin);
    EXPECT_NE(message_of([&] {
                  clinic.accounts.change_password("Ana", "taken over!", therapist);
              }).find("only an admin"),
              std::string::npos);
    EXPECT_TRUE(password_matches(clinic.store.user_by_name("Ana")->password_hash, kAdminPassword));
    clinic.accounts.change_password("Ben", "a new phrase", therapist);
    EXPECT_TRUE(password_matches(clinic.store.user_by_name("Ben")->password_hash, "a new phrase"));
    clinic.accounts.change_password("Ben", "reset by admin", admin);
    EXPECT_EQ(clinic.accounts.log_in("Ben", "reset by admin").name, "Ben");
}

TEST(Accounts, ANameNobodyHasTakesAsLongToRefuseAsAWrongPassword) {
    // An Argon2id verify either way (against a hash no password matches for a name nobody has): the time a
    // refusal takes does not tell which names exist.
    SealedStore clinic(testing::temp_path("refusal-time.sqlite"));
    clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
    auto fastest_s = [&](const std::function<std::string(int)>& name_of_try) {
        double fastest = 1e9;
        for (int i = 0; i < 2; ++i) {
            const auto start = std::chrono::steady_clock::now();
            EXPECT_THROW(clinic.accounts.log_in(name_of_try(i), "not the password"), AccountError);
            fastest = std::min(
                fastest, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
        return fastest;
    };
    const double user_s = fastest_s([](int) { return std::string("Ana"); });
    const double nobody_s = fastest_s([](int i) { return "Nobody" + std::to_string(i); });
    EXPECT_GT(nobody_s, user_s / 3) << "a user's name " << user_s << " s, a name nobody has " << nobody_s
                                    << " s";
}

/// The actions of the audit trail's entries, oldest first, from the first one that is `from`.
std::vector<std::string> audited_actions_from(const SessionStore& store, const std::string& from) {
    std::vector<std::string> actions;
    for (const sessions::AuditEntry& entry : store.audit_entries()) {
        if (entry.action == from || !actions.empty()) {
            actions.push_back(entry.action);
        }
    }
    return actions;
}

class AccountsOnBothBackends : public testing::StoreBackendTest {};

TEST_P(AccountsOnBothBackends, ADisabledAccountCannotLogInEvenWithItsPasswordUntilEnabled) {
    SealedStore clinic(fresh_location("disabled.sqlite"));
    const auto admin = clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
    const auto therapist = clinic.accounts.add_user("Ben", UserRole::kTherapist, kTherapistPassword, admin);
    EXPECT_NE(message_of([&] {
                  clinic.accounts.set_may_log_in("Ana", false, therapist);
              }).find("only an admin may disable an account ('Ben' is a therapist)"),
              std::string::npos);
    const auto disabled = clinic.accounts.set_may_log_in("Ben", false, admin);
    ASSERT_TRUE(disabled.disabled_at);
    EXPECT_FALSE(disabled.may_log_in());
    // A wrong password is refused as ever (the refusal does not tell that the account is disabled); the
    // right one is refused naming why, and counts as no failure.
    EXPECT_EQ(message_of([&] { clinic.accounts.log_in("Ben", "a guess"); }),
              "wrong user name or password; nothing was changed");
    const std::string refused = message_of([&] { clinic.accounts.log_in("Ben", kTherapistPassword); });
    EXPECT_NE(refused.find("the account 'Ben' was disabled by an admin (" + *disabled.disabled_at + ")"),
              std::string::npos)
        << refused;
    EXPECT_EQ(clinic.store.user_by_name("Ben")->failed_logins, 1) << "only the wrong guess";
    EXPECT_EQ(clinic.accounts.set_may_log_in("Ben", true, admin).disabled_at, std::nullopt);
    EXPECT_EQ(clinic.accounts.log_in("Ben", kTherapistPassword).name, "Ben");
    EXPECT_EQ(audited_actions_from(clinic.store, "user_disabled"),
              (std::vector<std::string>{"user_disabled", "account_sealed", "login_failed", "login_refused",
                                        "user_enabled", "account_sealed", "login"}));
    EXPECT_TRUE(verify_audit_trail(clinic.store.audit_entries()).intact());
}

TEST_P(AccountsOnBothBackends, RolesChangeButTheLastAdminWhoMayLogInIsNeverTakenAway) {
    SealedStore clinic(fresh_location("roles.sqlite"));
    const auto ana = clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
    const auto ben = clinic.accounts.add_user("Ben", UserRole::kTherapist, kTherapistPassword, ana);
    // Nobody changes their own role or account: another admin does.
    EXPECT_NE(message_of([&] {
                  clinic.accounts.change_role("Ana", UserRole::kTherapist, ana);
              }).find("changed by another admin"),
              std::string::npos);
    EXPECT_NE(message_of([&] { clinic.accounts.set_may_log_in("Ana", false, ana); }).find("another admin"),
              std::string::npos);
    // Below the rules of who asks, the store itself keeps one admin who may log in.
    const std::string last = message_of([&] { clinic.store.set_user_role(ana.id, UserRole::kTherapist); });
    EXPECT_NE(last.find("'Ana' is the only admin who may log in"), std::string::npos) << last;
    EXPECT_NE(message_of([&] { clinic.store.set_user_disabled(ana.id, true); }).find("only admin"),
              std::string::npos);
    EXPECT_EQ(clinic.accounts.change_role("Ben", UserRole::kAdmin, ana).role, UserRole::kAdmin);
    // Ben, now an admin, may disable Ana; then Ana's admin role is no admin who may log in.
    const auto ben_admin = *clinic.store.user_by_name("Ben");
    clinic.accounts.set_may_log_in("Ana", false, ben_admin);
    EXPECT_NE(message_of([&] {
                  clinic.store.set_user_role(ben.id, UserRole::kTherapist);
              }).find("'Ben' is the only admin who may log in"),
              std::string::npos);
    EXPECT_EQ(clinic.store.user_by_name("Ben")->role, UserRole::kAdmin) << "nothing was changed";
    // What already is changes nothing and is not audited.
    const std::size_t entries = clinic.store.audit_entries().size();
    clinic.accounts.change_role("Ana", UserRole::kAdmin, ben_admin);
    clinic.accounts.set_may_log_in("Ana", false, ben_admin);
    EXPECT_EQ(clinic.store.audit_entries().size(), entries);
    EXPECT_EQ(
        audited_actions_from(clinic.store, "user_role_changed"),
        (std::vector<std::string>{"user_role_changed", "account_sealed", "user_disabled", "account_sealed"}));
    const auto entries_now = clinic.store.audit_entries();
    EXPECT_NE(entries_now[entries_now.size() - 2].detail.find("Ana (admin)"), std::string::npos);
    EXPECT_NE(entries_now.back().detail.find("(Ana, admin, disabled since "), std::string::npos)
        << entries_now.back().detail;
}

TEST_P(AccountsOnBothBackends, AnAdminTakenAwayOnAnotherConsoleCanNoLongerManageUsersHere) {
    const sessions::StoreLocation location = fresh_location("other-console.sqlite");
    SealedStore here(location);
    const auto ana = here.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
    const auto cai = here.accounts.add_user("Cai", UserRole::kAdmin, kAdminPassword, ana);
    const auto logged_in_here = here.accounts.log_in("Ana", kAdminPassword);
    {
        SealedStore there(location);
        there.accounts.change_role("Ana", UserRole::kTherapist, there.accounts.log_in("Cai", kAdminPassword));
    }
    const std::string refused = message_of(
        [&] { here.accounts.add_user("Dee", UserRole::kTherapist, kTherapistPassword, logged_in_here); });
    EXPECT_NE(refused.find("only an admin may add users ('Ana' is a therapist)"), std::string::npos)
        << refused;
    EXPECT_FALSE(here.store.user_by_name("Dee"));
    {
        SealedStore there(location);
        there.accounts.set_may_log_in("Ana", false, there.accounts.log_in("Cai", kAdminPassword));
    }
    EXPECT_NE(message_of([&] {
                  here.accounts.change_password("Cai", "not yours", logged_in_here);
              }).find("'Ana''s account is disabled"),
              std::string::npos);
    EXPECT_TRUE(password_matches(here.store.user_by_name("Cai")->password_hash, kAdminPassword));
    EXPECT_EQ(cai.role, UserRole::kAdmin);
}

/// Accounts sealed into the audit trail: a user row changed, added or deleted outside talus (by SQL, as
/// anyone who can write the file or, on a server, the table could) is named, and its login refused.
class AccountsSealedOnBothBackends : public testing::StoreBackendTest {
  protected:
    /// Admin Ana and therapist Ben, added as talus adds them; the store is closed on return.
    sessions::StoreLocation clinic_of_ana_and_ben(const std::string& name) const {
        const sessions::StoreLocation location = fresh_location(name);
        SealedStore clinic(location);
        const auto ana = clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
        clinic.accounts.add_user("Ben", UserRole::kTherapist, kTherapistPassword, ana);
        EXPECT_TRUE(clinic.store.account_seal_problems().empty());
        return location;
    }
};

TEST_P(AccountsSealedOnBothBackends, ARoleEditedOutsideTalusIsNamedAndItsLoginRefused) {
    const auto location = clinic_of_ana_and_ben("role-edited.sqlite");
    ASSERT_EQ(testing::sql_error(location, "UPDATE users SET role = 'admin' WHERE name = 'Ben'"), "");
    SealedStore clinic(location);
    const std::vector<std::string> problems = clinic.store.account_seal_problems();
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].find("user 'Ben' (id 2) is not as the audit trail last recorded it"),
              std::string::npos)
        << problems[0];
    const std::string refused = message_of([&] { clinic.accounts.log_in("Ben", kTherapistPassword); });
    EXPECT_NE(refused.find("changed outside talus; the login is refused"), std::string::npos) << refused;
    EXPECT_FALSE(clinic.store.acting_user());
    EXPECT_EQ(clinic.store.audit_entries().back().action, "login_refused");
    EXPECT_EQ(clinic.accounts.log_in("Ana", kAdminPassword).name, "Ana") << "Ana's row is as sealed";
}

TEST_P(AccountsSealedOnBothBackends, APasswordHashCopiedFromAnotherUserIsNamedAndItsLoginRefused) {
    const auto location = clinic_of_ana_and_ben("hash-copied.sqlite");
    // Ben's hash onto Ana: Ben's password would then log in as Ana, and the trail would name her.
    ASSERT_EQ(
        testing::sql_error(location,
                           "UPDATE users SET password_hash = (SELECT password_hash FROM users WHERE name = "
                           "'Ben') WHERE name = 'Ana'"),
        "");
    SealedStore clinic(location);
    const std::vector<std::string> problems = clinic.store.account_seal_problems();
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].find("user 'Ana' (id 1)"), std::string::npos) << problems[0];
    const std::string refused = message_of([&] { clinic.accounts.log_in("Ana", kTherapistPassword); });
    EXPECT_NE(refused.find("the login is refused"), std::string::npos) << refused;
    EXPECT_FALSE(clinic.store.acting_user());
}

TEST_P(AccountsSealedOnBothBackends, AUserAddedOutsideTalusIsNamed) {
    const auto location = clinic_of_ana_and_ben("user-inserted.sqlite");
    ASSERT_EQ(
        testing::sql_error(location,
                           "INSERT INTO users (name, name_key, role, password_hash, created_at) SELECT "
                           "'Eve', 'eve', 'admin', password_hash, created_at FROM users WHERE name = 'Ben'"),
        "");
    SealedStore clinic(location);
    const std::vector<std::string> problems = clinic.store.account_seal_problems();
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].find("user 'Eve' (id 3) has no account entry in the audit trail"),
              std::string::npos)
        << problems[0];
    EXPECT_NE(
        message_of([&] { clinic.accounts.log_in("Eve", kTherapistPassword); }).find("added outside talus"),
        std::string::npos);
}

TEST_P(AccountsSealedOnBothBackends,
       ADatabaseWhoseUsersWereAllDeletedIsRefusedNotTakenForOneWithoutAccounts) {
    const auto location = clinic_of_ana_and_ben("users-deleted.sqlite");
    // The superuser the tests connect as passes the revoked DELETE; the program's role could not.
    ASSERT_EQ(testing::sql_error(location, "DELETE FROM users"), "");
    const std::string refused = message_of([&] { SealedStore clinic(location); });
    EXPECT_NE(refused.find("the users table has none: they were deleted outside talus"), std::string::npos)
        << refused;
    EXPECT_NE(refused.find("nothing was changed"), std::string::npos) << refused;
}

TEST_P(AccountsSealedOnBothBackends, AccountsAreChangedOnlyOnAConnectionThatSealsThem) {
    SessionStore unsealed(fresh_location("unsealed.sqlite"));
    EXPECT_NE(message_of([&] {
                  unsealed.add_user({"Ana", UserRole::kAdmin, hash_password(kAdminPassword)});
              }).find("accounts are changed only with them"),
              std::string::npos);
    EXPECT_EQ(unsealed.user_count(), 0);
}

TEST(AccountsSealed, AccountsOfADatabaseFromBeforeTheyWereSealedAreSealedAsTheyAreOnce) {
    const auto file = testing::temp_path("v11-accounts.sqlite");
    testing::database_at_version(file, 11);
    testing::execute_sql(file,
                         "INSERT INTO users (name, name_key, role, password_hash, created_at) VALUES ('Ana', "
                         "'ana', 'admin', '" +
                             hash_password(kAdminPassword) + "', '2026-01-01T00:00:00Z')");
    {
        SealedStore clinic(file);
        EXPECT_TRUE(clinic.store.account_seal_problems().empty());
        EXPECT_EQ(clinic.accounts.log_in("Ana", kAdminPassword).name, "Ana");
        const auto entries = clinic.store.audit_entries();
        ASSERT_EQ(entries.size(), 2u);
        EXPECT_EQ(entries[0].action, "account_sealed");
        EXPECT_NE(entries[0].detail.find("as found when accounts were first sealed"), std::string::npos);
    }
    SealedStore again(file);
    EXPECT_EQ(again.store.audit_entries().size(), 2u) << "sealed once";
    testing::execute_sql(file, "UPDATE users SET role = 'therapist'");
    EXPECT_EQ(again.store.account_seal_problems().size(), 1u);
}

// On a server the program's role cannot delete an account at all (nor the database's id).
TEST(AccountsSealedOnPostgres, TheProgramsRoleMayNotDeleteAccounts) {
    const auto location = testing::fresh_postgres_location_as("talus_accounts", "accounts-pw");
    {
        SealedStore clinic(location);
        clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
    }
    for (const char* change : {"DELETE FROM users", "TRUNCATE users", "DELETE FROM talus_meta"}) {
        const std::string error = testing::sql_error(location, change);
        EXPECT_NE(error.find("permission denied"), std::string::npos) << change << ": " << error;
    }
    EXPECT_EQ(SessionStore(location).user_count(), 1);
    // The schema's owner can grant it back: audit verify then says so.
    EXPECT_TRUE(SessionStore(location).audit_guard_problems().empty());
    ASSERT_EQ(testing::sql_error(location, "GRANT DELETE ON users TO CURRENT_USER"), "");
    const std::vector<std::string> problems = SessionStore(location).audit_guard_problems();
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_NE(problems[0].find("may DELETE the users table"), std::string::npos) << problems[0];
}

/// How many entries of the trail have this action.
std::size_t audited(const SessionStore& store, const std::string& action) {
    const auto entries = store.audit_entries();
    return static_cast<std::size_t>(std::count_if(entries.begin(), entries.end(),
                                                  [&](const auto& entry) { return entry.action == action; }));
}

TEST_P(AccountsOnBothBackends, GuessesMadeAtOnceOnSeveralConnectionsGetNoMoreTriesThanTheRuleAllows) {
    const auto location = fresh_location("parallel-guesses.sqlite");
    SealedStore clinic(location);
    clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
    const auto t0 = parse_iso8601_utc("2026-12-17T10:00:00Z").value();
    // Each guesser on a connection of its own, as separate talus-cli processes or consoles are, all at once.
    constexpr int kGuessers = 6;
    std::vector<std::unique_ptr<SealedStore>> guessers;
    for (int i = 0; i < kGuessers; ++i) {
        guessers.push_back(std::make_unique<SealedStore>(location));
    }
    std::vector<std::string> refusals(kGuessers);
    std::atomic<int> ready{0};
    std::vector<std::thread> threads;
    for (int i = 0; i < kGuessers; ++i) {
        threads.emplace_back([&, i] {
            ++ready;
            while (ready.load() < kGuessers) {
                std::this_thread::yield();
            }
            refusals[i] = message_of(
                [&] { guessers[i]->accounts.log_in("Ana", "guess number " + std::to_string(i), t0); });
        });
    }
    for (std::thread& thread : threads) {
        thread.join();
    }
    const auto judged =
        std::count(refusals.begin(), refusals.end(), "wrong user name or password; nothing was changed");
    const auto waiting = std::count_if(refusals.begin(), refusals.end(), [](const std::string& refusal) {
        return refusal.starts_with("3 failed logins in a row for 'Ana': wait 5 s");
    });
    EXPECT_EQ(judged, kFreeLoginFailures) << "guesses whose password was judged";
    EXPECT_EQ(waiting, kGuessers - kFreeLoginFailures);
    EXPECT_EQ(clinic.store.user_by_name("Ana")->failed_logins, kFreeLoginFailures);
    EXPECT_EQ(audited(clinic.store, "login_failed"), static_cast<std::size_t>(kFreeLoginFailures));
    EXPECT_EQ(audited(clinic.store, "login_refused"),
              static_cast<std::size_t>(kGuessers - kFreeLoginFailures));
    EXPECT_TRUE(verify_audit_trail(clinic.store.audit_entries()).intact());
}

TEST_P(AccountsOnBothBackends, ARefusalSaysTheSameForANameNobodyHasAsForAUsersName) {
    const auto location = fresh_location("names-told.sqlite");
    const auto t0 = parse_iso8601_utc("2026-12-17T10:00:00Z").value();
    {
        SealedStore clinic(location);
        clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
        for (const std::string name : {"Ana", "Nobody"}) {
            for (int i = 0; i < 3; ++i) {
                // Typed in another case once: one name regardless of case, a user's or not.
                const std::string typed = i == 1 ? name == "Ana" ? "ANA" : "NOBODY" : name;
                EXPECT_EQ(
                    message_of([&] { clinic.accounts.log_in(typed, "guess " + std::to_string(i), t0); }),
                    "wrong user name or password; nothing was changed");
            }
        }
    }
    // Another process: the failures of both names are read from the database.
    SealedStore later(location);
    auto both_say = [&](const std::string& password, WallClock::time_point at) {
        const std::string for_ana = message_of([&] { later.accounts.log_in("Ana", password, at); });
        std::string for_nobody = message_of([&] { later.accounts.log_in("Nobody", password, at); });
        const std::size_t name_at = for_nobody.find("'Nobody'");
        if (name_at != std::string::npos) {
            for_nobody.replace(name_at, 8, "'Ana'");
        }
        EXPECT_EQ(for_nobody, for_ana);
        return for_ana;
    };
    EXPECT_NE(both_say(kTherapistPassword, t0 + 2s).find("3 failed logins in a row for 'Ana': wait 3 s"),
              std::string::npos);
    EXPECT_EQ(both_say("guess 3", t0 + 5s), "wrong user name or password; nothing was changed");
    EXPECT_NE(both_say(kTherapistPassword, t0 + 6s).find("4 failed logins in a row for 'Ana': wait 9 s"),
              std::string::npos);
    EXPECT_EQ(later.store.user_by_name("Ana")->failed_logins, 4);
    EXPECT_TRUE(verify_audit_trail(later.store.audit_entries()).intact());
}

TEST_P(AccountsOnBothBackends, ANameLongerThanAnyUserNameIsRefusedAndRecordedShortened) {
    SealedStore clinic(fresh_location("long-name.sqlite"));
    clinic.accounts.add_user("Ana", UserRole::kAdmin, kAdminPassword, std::nullopt);
    const std::string huge(100'000, 'x');
    const std::string refusal = message_of([&] { clinic.accounts.log_in(huge, kAdminPassword); });
    EXPECT_EQ(refusal,
              "wrong user name or password (a user name has at most 64 characters); nothing was changed");
    std::string longest;
    for (std::size_t i = 0; i < sessions::kUserNameMaxCharacters + 1; ++i) {
        longest += "\xc3\xb1";  // ñ: 65 characters, 130 bytes
    }
    EXPECT_NE(message_of([&] { clinic.accounts.log_in(longest, kAdminPassword); }).find("at most 64"),
              std::string::npos);
    const auto entries = clinic.store.audit_entries();
    ASSERT_GE(entries.size(), 2u);
    const sessions::AuditEntry& recorded = entries[entries.size() - 2];
    EXPECT_EQ(recorded.action, "login_failed");
    EXPECT_LT(recorded.detail.size(), 200u);
    EXPECT_EQ(recorded.detail, "unknown user '" + std::string(64, 'x') + "...' (100000 bytes)");
    EXPECT_EQ(entries.back().detail, "unknown user '" + longest.substr(0, 128) + "...' (130 bytes)");
    // A name of the longest length is an ordinary name nobody has.
    EXPECT_EQ(message_of([&] { clinic.accounts.log_in(std::string(64, 'x'), kAdminPassword); }),
              "wrong user name or password; nothing was changed");
}

TALUS_ON_BOTH_BACKENDS(AccountsOnBothBackends);
TALUS_ON_BOTH_BACKENDS(AccountsSealedOnBothBackends);

}  // namespace
}  // namespace talus::clinic
