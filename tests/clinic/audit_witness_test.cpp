// The console's own witness of the audit trail: the trail's end kept outside the database, so that entries
// cut off the end (which leave an intact, shorter chain) are seen at the next check, said once, recorded in
// the trail, and the witness starts again from the trail as it is; a rewritten entry is said at every check
// and recorded once. The triggers are dropped as someone with the file (or the server) would.
#include "talus/clinic/audit_witness.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <fstream>

#include <gtest/gtest.h>

#include "support/file_modes.hpp"
#include "support/store_backends.hpp"
#include "support/temp_paths.hpp"

namespace talus::clinic {
namespace {

using sessions::SessionStore;

sessions::NewPatient patient_coded(const std::string& code) {
    sessions::NewPatient patient;
    patient.code = code;
    return patient;
}

std::int64_t count_of(const SessionStore& store, const std::string& action) {
    const auto entries = store.audit_entries();
    return std::count_if(entries.begin(), entries.end(),
                         [&](const sessions::AuditEntry& entry) { return entry.action == action; });
}

class AuditWitnessOnBothBackends : public testing::StoreBackendTest {
  protected:
    std::string drop_trigger(const std::string& name) const {
        return "DROP TRIGGER " + name +
               (backend() == sessions::StoreBackend::kPostgres ? " ON audit; " : "; ");
    }
    /// A sealed store with a few entries: patients added.
    SessionStore clinic(const sessions::StoreLocation& location, int patients) {
        SessionStore store(location);
        seal_audit_trail(store);
        for (int i = 0; i < patients; ++i) {
            store.add_patient(patient_coded("P-" + std::to_string(store.patients().size() + 1)));
        }
        return store;
    }
    std::filesystem::path folder = testing::temp_path("witness");
};

TEST_P(AuditWitnessOnBothBackends, EntriesCutOffTheEndAreSaidOnceRecordedAndTheWitnessStartsAgain) {
    const sessions::StoreLocation location = fresh_location("cut.sqlite");
    {
        SessionStore store = clinic(location, 3);
        AuditWitness witness(folder, location);
        EXPECT_TRUE(check_audit_witness(store, witness).intact());
        clinic(location, 0).add_patient(patient_coded("P-9"));  // another console, later
        keep_audit_end(store, witness);                         // at a login here
        std::vector<std::string> problems;
        ASSERT_EQ(witness.read(problems).size(), 2u);
        EXPECT_TRUE(problems.empty());
    }
    const std::int64_t end = SessionStore(location).last_audit_entry()->id;
    ASSERT_EQ(testing::sql_error(location, drop_trigger("audit_refuses_delete") +
                                               "DELETE FROM audit WHERE id >= " + std::to_string(end - 1)),
              "");
    SessionStore store = clinic(location, 0);
    AuditWitness witness(folder, location);
    const WitnessCheck check = check_audit_witness(store, witness);
    EXPECT_FALSE(check.intact());
    ASSERT_TRUE(check.not_held);
    EXPECT_EQ(check.not_held->anchor.id, end - 1) << "the oldest end it saw that is gone";
    EXPECT_NE(check.verdict.reason.find("entries were cut off its end"), std::string::npos)
        << check.verdict.reason;
    // Recorded in the trail itself, and the witness keeps the trail's end as it is now.
    ASSERT_EQ(count_of(store, "audit_trail_not_as_seen"), 1);
    EXPECT_NE(store.last_audit_entry()->detail.find("entry " + std::to_string(end - 1)), std::string::npos)
        << store.last_audit_entry()->detail;
    std::vector<std::string> problems;
    const auto kept = witness.read(problems);
    ASSERT_EQ(kept.size(), 1u);
    EXPECT_EQ(kept[0].anchor, audit_anchor_of(*store.last_audit_entry()));
    // Said once: the next check compares with the trail as it was reported.
    EXPECT_TRUE(check_audit_witness(store, witness).intact());
    EXPECT_EQ(count_of(store, "audit_trail_not_as_seen"), 1);
}

TEST_P(AuditWitnessOnBothBackends, ATrailUsedBeforeThatThisComputerNeverSawIsRecordedOnce) {
    const sessions::StoreLocation location = fresh_location("first-seen.sqlite");
    SessionStore store = clinic(location, 0);
    AuditWitness witness(folder, location);
    EXPECT_FALSE(check_audit_witness(store, witness).first_seen) << "an empty trail has nothing to miss";
    EXPECT_EQ(count_of(store, "audit_trail_first_seen"), 0);
    store.add_patient(patient_coded("P-1"));
    store.add_patient(patient_coded("P-2"));
    AuditWitness elsewhere(testing::temp_path("witness-of-a-new-console"), location);
    const WitnessCheck first = check_audit_witness(store, elsewhere);
    EXPECT_TRUE(first.intact());
    EXPECT_TRUE(first.first_seen);
    ASSERT_EQ(count_of(store, "audit_trail_first_seen"), 1);
    EXPECT_NE(store.last_audit_entry()->detail.find("kept no witness of the trail, which ended at entry 2"),
              std::string::npos)
        << store.last_audit_entry()->detail;
    EXPECT_FALSE(check_audit_witness(store, elsewhere).first_seen) << "said once";
    EXPECT_EQ(count_of(store, "audit_trail_first_seen"), 1);
    // A witness removed (as one would to hide a cut) is recorded again: the trail keeps both.
    std::filesystem::remove(elsewhere.file());
    EXPECT_TRUE(check_audit_witness(store, elsewhere).first_seen);
    EXPECT_EQ(count_of(store, "audit_trail_first_seen"), 2);
}

TEST_P(AuditWitnessOnBothBackends, ARewrittenEntryIsSaidAtEveryCheckAndRecordedOnce) {
    const sessions::StoreLocation location = fresh_location("rewritten.sqlite");
    SessionStore store = clinic(location, 4);
    AuditWitness witness(folder, location);
    ASSERT_TRUE(check_audit_witness(store, witness).intact());
    ASSERT_EQ(testing::sql_error(location, drop_trigger("audit_refuses_update") +
                                               "UPDATE audit SET detail = 'nothing happened' WHERE id = 2"),
              "");
    for (int check = 0; check < 2; ++check) {
        const WitnessCheck verdict = check_audit_witness(store, witness);
        EXPECT_FALSE(verdict.intact());
        EXPECT_EQ(verdict.verdict.first_broken_id, std::optional<std::int64_t>(2));
        EXPECT_FALSE(verdict.not_held) << "every kept anchor is still there";
    }
    EXPECT_EQ(count_of(store, "audit_trail_not_as_seen"), 1);
}

TALUS_ON_BOTH_BACKENDS(AuditWitnessOnBothBackends);

TEST(AuditWitness, AFileDamagedOrEditedByHandIsPassedOverLineByLineAndKeptOwnerOnly) {
    const auto folder = testing::temp_path("witness-damaged");
    const auto database = testing::temp_path("witness-damaged.sqlite");
    SessionStore store(database);
    seal_audit_trail(store);
    store.add_patient(patient_coded("P-1"));
    AuditWitness witness(folder, database);
    ASSERT_TRUE(check_audit_witness(store, witness).intact());
    { std::ofstream(witness.file(), std::ios::app) << "not an anchor\n\xff\xfe\n12:zz 2026\n"; }
    const WitnessCheck check = check_audit_witness(store, witness);
    EXPECT_TRUE(check.intact());
    ASSERT_EQ(check.problems.size(), 3u);
    EXPECT_NE(check.problems[0].find(witness.file().string() + " line 3"), std::string::npos)
        << check.problems[0];
    std::vector<std::string> problems;
    EXPECT_EQ(witness.read(problems).size(), 1u);
    struct stat status {};
    ASSERT_EQ(::stat(witness.file().c_str(), &status), 0);
    EXPECT_EQ(status.st_mode & 07777, 0600u);
    // Another database's witness is another file.
    EXPECT_NE(AuditWitness(folder, testing::temp_path("other.sqlite")).file(), witness.file());
}

TEST(AuditWitness, ItsFolderIsOwnerOnlyWhateverTheUmaskAndAnOpenOneIsTightened) {
    const testing::UmaskGuard umask(022);  // the usual one, which leaves new folders readable by all
    const auto data = testing::temp_path("witness-modes");
    const auto folder = data / "audit-witness";
    const auto database = testing::temp_path("witness-modes.sqlite");
    SessionStore store(database);
    seal_audit_trail(store);
    store.add_patient(patient_coded("P-1"));
    AuditWitness first(folder, database);
    ASSERT_TRUE(check_audit_witness(store, first).intact());
    EXPECT_EQ(testing::mode_of(folder), 0700u);
    EXPECT_EQ(testing::mode_of(data), 0700u);  // a missing parent is made as private
    // A folder an older console made readable by all is tightened at the next write.
    std::filesystem::permissions(folder, std::filesystem::perms(0755));
    store.add_patient(patient_coded("P-2"));
    AuditWitness witness(folder, database);
    ASSERT_TRUE(check_audit_witness(store, witness).intact());
    EXPECT_EQ(testing::mode_of(folder), 0700u);
    EXPECT_EQ(testing::mode_of(witness.file()), 0600u);
}

}  // namespace
}  // namespace talus::clinic
