// talus-cli on a PostgreSQL server: --db takes a postgresql:// URI as well as a file, and `db copy` moves a
// clinic from its file to an empty server with every table's rows counted, refusing a server that already
// holds one. Against the real server ctest starts (tests/CMakeLists.txt, pg_virtualenv).
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::testing {
namespace {

using nlohmann::json;

constexpr const char* kAdminPassword = "correct horse battery";

/// talus-cli with TALUS_PASSWORD set for the child alone.
CliResult run_as_admin(const std::vector<std::string>& words) {
    setenv("TALUS_PASSWORD", kAdminPassword, 1);
    CliResult result = run_cli(words);
    unsetenv("TALUS_PASSWORD");
    return result;
}

/// A clinic file with an admin, a patient with an assessment and pain, and a finished run of `samples`.
std::filesystem::path clinic_file(const std::string& name, std::size_t samples) {
    const std::filesystem::path file = write_temp_file(name, "");
    std::filesystem::remove(file);
    const std::int64_t run_id = database_with_finished_run(file, "P-9", samples);
    const CliResult added =
        run_as_admin({"users", "add", "--name", "Ana", "--role", "admin", "--db", file.string()});
    EXPECT_EQ(added.exit_status, 0) << added.err;
    sessions::SessionStore store(file);
    const auto patient = store.patient_by_code("P-9");
    store.add_assessment(patient->id, {{-10, 10}, {-10, 15}, {-5, 5}}, "week 1");
    store.record_pain(patient->id, run_id, {2, 3});
    return file;
}

TEST(ClinicDatabaseCliOnPostgres, CopiesAClinicToAnEmptyServerWithEveryCountChecked) {
    const auto file = clinic_file("copy-from.sqlite", 1500);
    const std::string server = fresh_postgres_location().connection_uri();
    const CliResult copied =
        run_as_admin({"db", "copy", "--from", file.string(), "--to", server, "--user", "Ana"});
    ASSERT_EQ(copied.exit_status, 0) << copied.err;
    const json rows = json::parse(copied.out)["rows"];
    EXPECT_EQ(rows["samples"], 1500);
    EXPECT_EQ(rows["patients"], 1);
    EXPECT_EQ(rows["users"], 1);
    EXPECT_EQ(rows["run_pain"], 1);
    EXPECT_GE(rows["audit"].get<int>(), 3);  // the admin added, the login, the copy itself
    EXPECT_NE(copied.err.find("every table's count matches"), std::string::npos) << copied.err;

    // What the server holds reads back as the file does, sample for sample.
    const sessions::SessionStore from(file);
    const sessions::SessionStore to(server);
    const auto run = from.runs().front();
    ASSERT_EQ(to.runs().size(), 1u);
    EXPECT_EQ(to.runs().front().plan_json, run.plan_json);
    const auto file_samples = from.samples(run.id);
    const auto server_samples = to.samples(run.id);
    ASSERT_EQ(server_samples.size(), file_samples.size());
    for (std::size_t i = 0; i < file_samples.size(); ++i) {
        EXPECT_EQ(server_samples[i].commanded.angles_rad, file_samples[i].commanded.angles_rad) << i;
        EXPECT_EQ(server_samples[i].measured_lengths_m, file_samples[i].measured_lengths_m) << i;
    }
    EXPECT_EQ(to.audit_entries().back().action, "clinic_copied");
    EXPECT_EQ(to.database_id(), from.database_id())
        << "the recovery files waiting for the file are the server's";

    // The copied trail verifies on the server, and the server takes new patients after the copied ids.
    const CliResult verified = run_as_admin({"audit", "verify", "--as", "Ana", "--db", server});
    EXPECT_EQ(verified.exit_status, 0) << verified.err << verified.out;
    const CliResult added =
        run_as_admin({"patients", "add", "--code", "P-10", "--db", server, "--user", "Ana"});
    EXPECT_EQ(added.exit_status, 0) << added.err;
}

TEST(ClinicDatabaseCliOnPostgres, ACopyIntoAServerThatHoldsAClinicIsRefusedAndChangesNothing) {
    const auto file = clinic_file("copy-twice.sqlite", 10);
    const std::string server = fresh_postgres_location().connection_uri();
    ASSERT_EQ(
        run_as_admin({"db", "copy", "--from", file.string(), "--to", server, "--user", "Ana"}).exit_status,
        0);
    const CliResult again =
        run_as_admin({"db", "copy", "--from", file.string(), "--to", server, "--user", "Ana"});
    EXPECT_EQ(again.exit_status, 2);
    EXPECT_NE(again.err.find("is not empty (1 rows in users, 1 rows in patients"), std::string::npos)
        << again.err;
    EXPECT_EQ(sessions::SessionStore(server).patients().size(), 1u);
    // Without the admin's login, a file with accounts is not copied at all.
    const CliResult anonymous =
        run_cli({"db", "copy", "--from", file.string(), "--to", fresh_postgres_location().connection_uri()});
    EXPECT_EQ(anonymous.exit_status, 2);
    EXPECT_NE(anonymous.err.find("give --user ADMIN"), std::string::npos) << anonymous.err;
}

TEST(ClinicDatabaseCliOnPostgres, DbTakesAUriAndNoMessageShowsItsPassword) {
    const std::string server = fresh_postgres_location_as("talus_cli", "cli-secret").connection_uri();
    const CliResult added = run_cli({"patients", "add", "--code", "P-1", "--db", server});
    ASSERT_EQ(added.exit_status, 0) << added.err;
    const CliResult listed = run_cli({"patients", "list", "--db", server});
    ASSERT_EQ(listed.exit_status, 0) << listed.err;
    EXPECT_NE(listed.out.find("P-1"), std::string::npos) << listed.out;
    std::string wrong = server;
    wrong.replace(wrong.find("cli-secret"), 10, "not-secret");
    const CliResult refused = run_cli({"patients", "list", "--db", wrong});
    EXPECT_EQ(refused.exit_status, 2);
    EXPECT_NE(refused.err.find("cannot connect"), std::string::npos) << refused.err;
    EXPECT_EQ(refused.err.find("not-secret"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("postgresql://talus_cli@/"), std::string::npos) << refused.err;
}

TEST(ClinicDatabaseCli, ABadUriOrCopyTargetIsAUsageErrorNamingIt) {
    expect_bad_input({"patients", "list", "--db", "mysql://db/clinic"}, "no database scheme 'mysql://'");
    expect_bad_input({"patients", "list", "--db", "postgresql://db/clinic?bogus=1"}, "malformed");
    expect_bad_input({"db", "copy", "--from", "a.sqlite", "--to", "b.sqlite"}, "to a PostgreSQL server");
    expect_bad_input({"db", "copy", "--to", "postgresql:///x"}, "needs --from FILE");
    expect_bad_input({"db", "check", "--db", "postgresql:///x"}, "checks its own");
}

}  // namespace
}  // namespace talus::testing
