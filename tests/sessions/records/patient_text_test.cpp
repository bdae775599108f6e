// Text in the store: refused before any write unless it is valid UTF-8 within its rules, codes unique
// regardless of case (also across a migration of a file that already has codes differing only in case),
// and old rows with other bytes read back repaired rather than breaking every reader.
#include <gtest/gtest.h>

#include "support/plans.hpp"
#include "support/store_backends.hpp"
#include "support/store_fixtures.hpp"
#include "support/temp_paths.hpp"
#include "talus/sessions/database_check.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

NewPatient with_code(const std::string& code) {
    NewPatient patient;
    patient.code = code;
    return patient;
}

void expect_refused(SessionStore& store, const NewPatient& patient, const std::string& named) {
    try {
        store.add_patient(patient);
        ADD_FAILURE() << "added a patient that should be refused for: " << named;
    } catch (const StoreError& error) {
        EXPECT_NE(std::string(error.what()).find(named), std::string::npos) << error.what();
    }
}

class PatientTextOnBothBackends : public testing::StoreBackendTest {};

TEST_P(PatientTextOnBothBackends, TextThatIsNotUtf8IsRefusedNamingTheFieldAndNothingIsWritten) {
    SessionStore store(fresh_location("utf8.sqlite"));
    NewPatient patient = with_code("P-1");
    patient.name = "Ana \xff";
    expect_refused(store, patient, "patient name is not valid UTF-8 (byte 0xFF at offset 4)");
    patient = with_code("P-\xc3");
    expect_refused(store, patient, "patient code");
    patient = with_code("P-1");
    patient.sport = "\xed\xa0\x80";  // a surrogate, which UTF-8 never carries
    expect_refused(store, patient, "patient sport is not valid UTF-8");
    patient = with_code("P-1");
    patient.notes = "\xc0\xaf";  // an overlong '/'
    expect_refused(store, patient, "patient notes is not valid UTF-8");
    patient = with_code("P-1");
    patient.name = "Ana\nMaría";
    expect_refused(store, patient, "control character (U+000A)");
    EXPECT_TRUE(store.patients().empty());

    const Patient ana = store.add_patient(with_code("P-1"));
    EXPECT_THROW(store.add_assessment(ana.id, {{-5, 5}, {-5, 5}, {-5, 5}}, "\xfe"), StoreError);
    EXPECT_TRUE(store.assessments(ana.id).empty());
    Patient changed = ana;
    changed.notes = "ok\x80";
    EXPECT_THROW(store.update_patient(changed), StoreError);
    EXPECT_EQ(store.patient(ana.id)->notes, "");
}

TEST_P(PatientTextOnBothBackends, NotesMayHoldLineBreaksAndEveryScript) {
    SessionStore store(fresh_location("scripts.sqlite"));
    NewPatient patient = with_code("Ñandú-7");
    patient.name = "José Ñúñez 山田 Σοφία";
    patient.notes = "grade II\n\tATFL partial tear\r\nno pain at rest 🙂";
    const Patient added = store.add_patient(patient);
    EXPECT_EQ(added.name, patient.name);
    EXPECT_EQ(added.notes, patient.notes);
    EXPECT_TRUE(added.repaired_fields.empty());
}

TEST_P(PatientTextOnBothBackends, CodesArePrintableTrimmedAndBounded) {
    SessionStore store(fresh_location("codes.sqlite"));
    EXPECT_EQ(store.add_patient(with_code("  P-7\t ")).code, "P-7");
    EXPECT_EQ(store.add_patient(with_code("\xc2\xa0P-8\xe3\x80\x80")).code, "P-8");  // no-break, ideographic
    expect_refused(store, with_code(" \t "), "needs a code");
    expect_refused(store,
                   with_code("P\x01"
                             "9"),
                   "control character (U+0001) at character 2");
    expect_refused(store,
                   with_code("P\xc2\x85"
                             "9"),
                   "control character (U+0085)");
    expect_refused(store,
                   with_code("P\xe2\x80\x8b"
                             "9"),
                   "invisible character (U+200B)");
    expect_refused(store,
                   with_code("P\xe2\x80\xae"
                             "9"),
                   "invisible character (U+202E)");
    expect_refused(store,
                   with_code("P\xc2\xa0"
                             "9"),
                   "space other than a plain one (U+00A0)");
    expect_refused(store, with_code("P\xef\xbf\xbd"), "replacement character");
    expect_refused(store, with_code(std::string(kPatientCodeMaxCharacters + 1, 'X')), "33 characters long");
    EXPECT_EQ(store.add_patient(with_code(std::string(kPatientCodeMaxCharacters, 'X'))).code.size(), 32u);
    // 32 characters of two bytes each are 32 characters.
    std::string accents;
    for (std::size_t i = 0; i < kPatientCodeMaxCharacters; ++i) {
        accents += "\xc3\xa9";
    }
    EXPECT_NO_THROW(store.add_patient(with_code(accents)));
    EXPECT_EQ(store.patients().size(), 4u);
    EXPECT_EQ(store.patient_by_code(" P-7 ")->code, "P-7");
}

TEST_P(PatientTextOnBothBackends, CodesAreUniqueRegardlessOfCaseInEveryScript) {
    SessionStore store(fresh_location("case.sqlite"));
    for (const char* code : {"P-1", "\xc3\x91u-2", "\xce\xa3-3", "\xd0\x96-4", "\xc7\x85-5"}) {  // Ñ Σ Ж ǅ
        store.add_patient(with_code(code));
    }
    expect_refused(store, with_code("p-1"), "already exists as 'P-1' (codes are unique regardless of case)");
    expect_refused(store, with_code("\xc3\xb1U-2"), "already exists as");  // ñU-2
    expect_refused(store, with_code("\xcf\x83-3"), "already exists as");   // σ-3
    expect_refused(store, with_code("\xcf\x82-3"), "already exists as");   // final ς-3
    expect_refused(store, with_code("\xd0\xb6-4"), "already exists as");   // ж-4
    expect_refused(store, with_code("\xc7\x84-5"), "already exists as");   // Ǆ-5
    expect_refused(store, with_code("P-1"), "'P-1' already exists");
    EXPECT_EQ(store.patients().size(), 5u);
    EXPECT_EQ(store.patient_by_code("p-1")->code, "P-1");
    EXPECT_EQ(store.patient_by_code("\xcf\x83-3")->code, "\xce\xa3-3");
    // Renaming into another patient's code in another case is refused; changing one's own case is not.
    Patient first = *store.patient_by_code("P-1");
    first.code = "\xce\xa3-3";
    EXPECT_THROW(store.update_patient(first), StoreError);
    first.code = "p-1";
    store.update_patient(first);
    EXPECT_EQ(store.patient(first.id)->code, "p-1");
}

TEST(PatientText, AMigrationKeepsOldCodesThatDifferOnlyInCaseAndSaysWhichToRename) {
    const auto file = testing::temp_path("old-duplicates.sqlite");
    testing::database_at_version(file, 3);
    testing::execute_sql(
        file,
        "INSERT INTO patients (code, sport, created_at) VALUES ('P-1', 'run', 'x'), ('p-1', 'ski', "
        "'x'), ('P-2', '', 'x'), (' p-2', '', 'x')");
    SessionStore store(file);
    EXPECT_EQ(store.schema_version(), kSchemaVersion);
    std::vector<std::string> about_case;
    for (const std::string& notice : store.notices()) {
        if (notice.find("differ only in case") != std::string::npos) {
            about_case.push_back(notice);
        }
    }
    ASSERT_EQ(about_case.size(), 2u);
    EXPECT_NE(about_case[0].find("'P-1' (id 1) and 'p-1' (id 2)"), std::string::npos) << about_case[0];
    EXPECT_NE(about_case[0].find("rename"), std::string::npos) << about_case[0];
    // Both stay, each found by its exact code; a new code like them is refused.
    EXPECT_EQ(store.patient_by_code("P-1")->sport, "run");
    EXPECT_EQ(store.patient_by_code("p-1")->sport, "ski");
    expect_refused(store, with_code("P-1"), "already exists");
    expect_refused(store, with_code("p-1"), "already exists");
    // The later one can still be edited, and renamed out of the clash.
    Patient later = *store.patient_by_code("p-1");
    later.sport = "skiing";
    store.update_patient(later);
    later.code = "P-3";
    store.update_patient(later);
    EXPECT_EQ(store.patient_by_code("p-3")->sport, "skiing");
    // The check reports what is left.
    const DatabaseCheck check = check_database(file);
    EXPECT_TRUE(check.intact());
    ASSERT_EQ(check.warnings.size(), 1u);
    EXPECT_NE(check.warnings[0].find("' p-2'"), std::string::npos) << check.warnings[0];
}

TEST(PatientText, OldRowsWithOtherBytesAreReadRepairedAndSaySo) {
    // What a talus that did not check its text left: a code and a name that are not UTF-8.
    const auto file = testing::temp_path("old-bytes.sqlite");
    testing::database_at_version(file, 3);
    testing::execute_sql(
        file,
        "INSERT INTO patients (code, created_at) VALUES ('OK-1', 'x'); "
        "INSERT INTO patients (code, name, notes, created_at) VALUES (CAST(X'4f4c442dff' AS TEXT), "
        "CAST(X'416e61c3' AS TEXT), CAST(X'e28228' AS TEXT), 'x'), (CAST(X'4f4c442dfe' AS TEXT), '', "
        "'', 'x')");
    SessionStore store(file);
    const std::vector<Patient> all = store.patients();
    ASSERT_EQ(all.size(), 3u);
    EXPECT_EQ(all[0].code, "OK-1");
    EXPECT_TRUE(all[0].repaired_fields.empty());
    const Patient& old = all[1].id == 2 ? all[1] : all[2];
    EXPECT_EQ(old.code, "OLD-\xef\xbf\xbd");
    EXPECT_EQ(old.name, "Ana\xef\xbf\xbd");
    EXPECT_EQ(old.notes, "\xef\xbf\xbd(");  // E2 82 is one character cut short, then '('
    EXPECT_EQ(old.repaired_fields, (std::vector<std::string>{"code", "name", "notes"}));
    // Found by what it shows (the first of the two that show the same), and fixed by a proper code.
    const std::optional<Patient> shown = store.patient_by_code("OLD-\xef\xbf\xbd");
    ASSERT_TRUE(shown);
    EXPECT_EQ(shown->id, 2);
    Patient fixed = *shown;
    EXPECT_THROW(store.update_patient(fixed), StoreError);  // the code still holds the replacement character
    fixed.code = "OLD-2";
    store.update_patient(fixed);
    EXPECT_TRUE(store.patient(2)->repaired_fields.empty());  // kept now as it was shown: valid UTF-8
    EXPECT_EQ(store.patient(2)->code, "OLD-2");
    EXPECT_EQ(store.patient(2)->name, "Ana\xef\xbf\xbd");
    EXPECT_EQ(store.patient_by_code("old-2")->id, 2);
}

TEST_P(PatientTextOnBothBackends, WhatADeviceSaysIsLoggedWhateverItsBytes) {
    auto fixture = testing::store_with_run(fresh_location("device-bytes.sqlite"));
    std::vector<LoggedSample> samples = testing::logged_samples(2);
    samples[1].device = DeviceReport{1.0, "mov\xffing", 0};
    fixture.store.append(fixture.run.id, samples);
    fixture.store.add_event(fixture.run.id, RunEvent{1.0, EventKind::kFault, "frame \x01\xfe garbled"});
    EXPECT_EQ(fixture.store.samples(fixture.run.id)[1].device->state, "mov\xef\xbf\xbding");
    EXPECT_EQ(fixture.store.events(fixture.run.id)[0].event.message, "frame \x01\xef\xbf\xbd garbled");
}

TEST_P(PatientTextOnBothBackends, APlanWithTextThatIsNotUtf8IsRefusedBeforeItIsSaved) {
    SessionStore store(fresh_location("plan-bytes.sqlite"));
    SessionPlan plan = testing::single_exercise_plan(Movement::kEversion, 0, 8, 5);
    plan.notes = "week \xff";
    try {
        store.save_plan(plan);
        ADD_FAILURE() << "saved";
    } catch (const StoreError& error) {
        EXPECT_NE(std::string(error.what()).find("plan notes is not valid UTF-8"), std::string::npos)
            << error.what();
    }
    EXPECT_TRUE(store.plans().empty());
}

TALUS_ON_BOTH_BACKENDS(PatientTextOnBothBackends);

}  // namespace
}  // namespace talus::sessions
