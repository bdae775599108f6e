// The clinic holds the database, the one device profile and the patient; neither the database nor the
// profile changes under a run (its log goes to that database, its platform moves with that geometry) or
// under a homing move, and the clinic says why.
#include "talus/clinic/clinic.hpp"

#include <sys/stat.h>

#include <QSignalSpy>
#include <gtest/gtest.h>

#include "support/checklists.hpp"
#include "support/clinic_scratch.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "talus/clinic/accounts.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/resources/embedded_resources.hpp"

namespace talus::clinic {
namespace {

using sessions::RunOutcome;

kinematics::DeviceProfile paper_profile() {
    return kinematics::parse_device_profile(resources::paper_device_profile_json());
}

class ClinicTest : public ::testing::Test {
  protected:
    testing::ScratchClinic scratch;
    RunService runs;
    Clinic clinic{runs};
    std::optional<RunEnding> ending;

    void SetUp() override {
        ASSERT_EQ(clinic.open_database(scratch.database_path()), QString());
        ASSERT_EQ(clinic.set_profile(testing::default_profile()), QString());
        clinic.select_patient(scratch.patient().id);
        ASSERT_TRUE(clinic.patient());
        QObject::connect(&runs, &RunService::finished, [this](const RunEnding& ended) { ending = ended; });
    }

    void start_a_long_run() {
        const RunRequest request{*clinic.patient(),
                                 testing::gentle_plan(20),
                                 std::nullopt,
                                 {QStringLiteral("sim"), clinic.profile(), testing::kTimeScale},
                                 kinematics::FootSide::kRight,
                                 testing::complete_checklist()};
        const std::optional<RunRefusal> refused = runs.start(*clinic.store(), request);
        ASSERT_FALSE(refused) << refused->message.toStdString();
    }
};

TEST_F(ClinicTest, StartsOnTheShippedProfileWithNoDatabase) {
    RunService idle;
    const Clinic fresh(idle);
    EXPECT_EQ(fresh.profile(), testing::default_profile());
    EXPECT_EQ(fresh.store(), nullptr);
    EXPECT_FALSE(fresh.patient());
}

TEST_F(ClinicTest, ADatabaseInFoldersNotYetMadeGetsOwnerOnlyFolders) {
    const QString folder = scratch.path(QStringLiteral("clinic/records"));
    ASSERT_EQ(clinic.open_database(folder + QStringLiteral("/talus.sqlite")), QString());
    for (const QString& made : {scratch.path(QStringLiteral("clinic")), folder}) {
        struct stat status {};
        ASSERT_EQ(::stat(made.toStdString().c_str(), &status), 0) << made.toStdString();
        EXPECT_EQ(status.st_mode & 0777, 0700u) << made.toStdString();
    }
}

TEST_F(ClinicTest, TheSameProfileAgainChangesNothingAndAnotherIsUsedEverywhere) {
    QSignalSpy changed(&clinic, &Clinic::profile_changed);
    EXPECT_EQ(clinic.set_profile(testing::default_profile()), QString());
    EXPECT_EQ(changed.count(), 0);
    const kinematics::DeviceProfile paper = paper_profile();
    EXPECT_EQ(clinic.set_profile(paper), QString());
    EXPECT_EQ(changed.count(), 1);
    EXPECT_EQ(clinic.profile(), paper);
    EXPECT_DOUBLE_EQ(clinic.mechanism().pivot_m.z(), paper.pivot_height_m);
}

TEST_F(ClinicTest, ADatabaseChangeIsRefusedWhileARunPlaysAndTheRunsLogSurvives) {
    start_a_long_run();
    ASSERT_TRUE(testing::wait_until([this] {
        const auto progress = runs.progress();
        return progress && progress->state == device::StreamerState::kPlaying;
    }));
    QSignalSpy database_changed(&clinic, &Clinic::database_changed);
    const QString other = scratch.path(QStringLiteral("other.sqlite"));
    const QString refused = clinic.open_database(other);
    EXPECT_TRUE(refused.contains(QStringLiteral("run is in progress"))) << refused.toStdString();
    EXPECT_EQ(clinic.database_path(), scratch.database_path());
    EXPECT_EQ(database_changed.count(), 0);
    EXPECT_TRUE(clinic.patient());
    EXPECT_TRUE(runs.running());

    runs.stop();
    ASSERT_TRUE(testing::wait_until([this] { return ending.has_value(); }));
    EXPECT_EQ(ending->outcome, RunOutcome::kStopped);
    // Everything went into the database the run started in.
    EXPECT_FALSE(ending->log_problem);
    const auto stored = clinic.store()->runs(clinic.patient()->id);
    ASSERT_EQ(stored.size(), 1u);
    EXPECT_EQ(stored.front().outcome, RunOutcome::kStopped);
    EXPECT_EQ(stored.front().sample_count, ending->samples_kept);
    EXPECT_EQ(ending->samples_kept, ending->progress.setpoints_sent);

    // Once nothing moves, the change is made.
    EXPECT_EQ(clinic.open_database(other), QString());
    EXPECT_EQ(clinic.database_path(), other);
    EXPECT_EQ(database_changed.count(), 1);
}

TEST_F(ClinicTest, AProfileChangeIsRefusedWhileARunPlays) {
    start_a_long_run();
    QSignalSpy profile_changed(&clinic, &Clinic::profile_changed);
    const QString refused = clinic.set_profile(paper_profile());
    EXPECT_TRUE(refused.contains(QStringLiteral("run is in progress"))) << refused.toStdString();
    EXPECT_EQ(clinic.profile(), testing::default_profile());
    EXPECT_EQ(profile_changed.count(), 0);
    EXPECT_EQ(clinic.set_profile(testing::default_profile()), QString());  // the same one: nothing to refuse

    runs.emergency_stop();
    ASSERT_TRUE(testing::wait_until([this] { return ending.has_value(); }));
    EXPECT_EQ(clinic.set_profile(paper_profile()), QString());
    EXPECT_EQ(profile_changed.count(), 1);
}

TEST_F(ClinicTest, NeitherChangesWhileTheDeviceHomes) {
    QSignalSpy homed(&runs, &RunService::homed);
    ASSERT_EQ(runs.home({QStringLiteral("sim"), clinic.profile(), testing::kTimeScale}), QString());
    const QString database = clinic.open_database(scratch.path(QStringLiteral("other.sqlite")));
    EXPECT_TRUE(database.contains(QStringLiteral("homing"))) << database.toStdString();
    const QString profile = clinic.set_profile(paper_profile());
    EXPECT_TRUE(profile.contains(QStringLiteral("homing"))) << profile.toStdString();
    EXPECT_EQ(clinic.database_path(), scratch.database_path());
    EXPECT_EQ(clinic.profile(), testing::default_profile());
    ASSERT_TRUE(testing::wait_until([&homed] { return !homed.isEmpty(); }, 30'000));
    EXPECT_EQ(clinic.why_settings_must_wait(), QString());
}

TEST_F(ClinicTest, ADatabaseThatCannotBeOpenedLeavesTheOpenOneInUse) {
    const QString folder = scratch.path(QString());  // a folder, not a file
    const QString refused = clinic.open_database(folder);
    EXPECT_FALSE(refused.isEmpty());
    EXPECT_EQ(clinic.database_path(), scratch.database_path());
    EXPECT_NE(clinic.store(), nullptr);
}

TEST_F(ClinicTest, ThePatientsLatestPainFreeRangeIsTheirs) {
    EXPECT_FALSE(clinic.patient_range());
    kinematics::RangeOfMotion range = kinematics::paper_clinical_range();
    range.dorsiflexion = {-12.0, 9.0};
    clinic.store()->add_assessment(clinic.patient()->id, range, "week 1");
    ASSERT_TRUE(clinic.patient_range());
    EXPECT_EQ(clinic.patient_range()->dorsiflexion, range.dorsiflexion);
}

/// Whether the clinic holds every answer of the checklist (strapped, limits confirmed, a pain rating).
bool answered(const Clinic& clinic) {
    const PreSessionChecklist& answers = clinic.checklist_answers();
    return answers.foot_strapped && answers.limits_confirmed_today && answers.pain_before.has_value();
}

TEST_F(ClinicTest, TheChecklistBelongsToOnePatientOneUserAndOneStart) {
    QSignalSpy changed(&clinic, &Clinic::checklist_changed);
    clinic.answer_checklist(testing::complete_checklist(2));
    ASSERT_TRUE(answered(clinic));
    EXPECT_EQ(changed.count(), 1);
    EXPECT_FALSE(clinic.checklist_answers().foot_side_confirmed);  // the Run screen's own choice

    // Another patient: nobody has checked them.
    sessions::NewPatient other;
    other.code = "CLIN-0002";
    const sessions::Patient second = clinic.store()->add_patient(other);
    clinic.select_patient(second.id);
    EXPECT_FALSE(answered(clinic));
    EXPECT_EQ(clinic.checklist_answers().pain_before, std::nullopt);
    EXPECT_EQ(changed.count(), 2);

    // Another user: a login, a logout, someone else logging in. The same user back after a lock keeps them.
    clinic.answer_checklist(testing::complete_checklist());
    clinic.set_user(7);
    EXPECT_FALSE(answered(clinic));
    clinic.answer_checklist(testing::complete_checklist());
    clinic.set_user(7);
    EXPECT_TRUE(answered(clinic));
    clinic.set_user(8);
    EXPECT_FALSE(answered(clinic));
    clinic.answer_checklist(testing::complete_checklist());
    clinic.set_user(std::nullopt);
    EXPECT_FALSE(answered(clinic));

    // One start: the next run asks again, and the notes went with the run.
    clinic.answer_checklist(testing::complete_checklist());
    clinic.note_for_next_run(sessions::RunEvent{0.0, sessions::EventKind::kNote, "a note", {}, {}});
    clinic.run_started();
    EXPECT_FALSE(answered(clinic));
    EXPECT_TRUE(clinic.notes_for_next_run().empty());

    // Another database has no patient chosen, and no answers.
    clinic.answer_checklist(testing::complete_checklist());
    ASSERT_EQ(clinic.open_database(scratch.path(QStringLiteral("other.sqlite"))), QString());
    EXPECT_FALSE(answered(clinic));
}

TEST_F(ClinicTest, APlanHandedToTheRunForOnePatientIsNotThereForAnother) {
    clinic.set_run_plan(testing::gentle_plan(2), 41);
    QSignalSpy plan_changed(&clinic, &Clinic::run_plan_changed);
    clinic.select_patient(scratch.patient().id);  // the same patient again: nothing changes
    EXPECT_TRUE(clinic.run_plan());
    EXPECT_EQ(plan_changed.count(), 0);

    sessions::NewPatient other;
    other.code = "CLIN-0002";
    clinic.select_patient(clinic.store()->add_patient(other).id);
    EXPECT_FALSE(clinic.run_plan());
    EXPECT_FALSE(clinic.run_plan_id());
    EXPECT_EQ(plan_changed.count(), 1);

    clinic.set_run_plan(testing::gentle_plan(2), std::nullopt);
    ASSERT_EQ(clinic.open_database(scratch.path(QStringLiteral("other.sqlite"))), QString());
    EXPECT_FALSE(clinic.run_plan());
}

/// The shipped profile loosened as a therapist did on another database: 0.5 m/s.
kinematics::DeviceProfile loosened() {
    kinematics::DeviceProfile loose = testing::default_profile();
    loose.name = "loose";
    loose.max_actuator_speed_m_s = 0.5;
    return loose;
}

TEST_F(ClinicTest, ADatabaseWithAccountsHoldsToTheProfileItsAdminChoseWhateverWasOpenBefore) {
    const sessions::UserAccount ana =
        Accounts(*clinic.store()).add_user("ana", sessions::UserRole::kAdmin, "correct horse", std::nullopt);
    clinic.store()->set_acting_user(ana);
    ASSERT_EQ(clinic.set_profile(paper_profile()), QString());
    clinic.authorise_profile();  // Ana applied it in Settings
    ASSERT_EQ(clinic.open_database(scratch.path(QStringLiteral("no-accounts.sqlite"))), QString());
    ASSERT_EQ(clinic.set_profile(loosened()), QString());  // nobody's word needed there
    EXPECT_FALSE(clinic.run_blocked());

    ASSERT_EQ(clinic.open_database(scratch.database_path()), QString());
    EXPECT_EQ(clinic.profile(), paper_profile());
    EXPECT_FALSE(clinic.run_blocked());
    // A therapist acting authorises nothing.
    const sessions::UserAccount ben =
        Accounts(*clinic.store()).add_user("ben", sessions::UserRole::kTherapist, "battery staple", ana);
    clinic.store()->set_acting_user(ben);
    ASSERT_EQ(clinic.set_profile(loosened()), QString());
    clinic.authorise_profile();
    ASSERT_EQ(clinic.open_database(scratch.database_path()), QString());
    EXPECT_EQ(clinic.profile(), paper_profile());
}

TEST_F(ClinicTest, ALooserProfileNoAdminOfTheDatabaseChoseMovesNothing) {
    Accounts(*clinic.store()).add_user("ana", sessions::UserRole::kAdmin, "correct horse", std::nullopt);
    ASSERT_EQ(clinic.open_database(scratch.path(QStringLiteral("no-accounts.sqlite"))), QString());
    ASSERT_EQ(clinic.set_profile(loosened()), QString());
    ASSERT_EQ(clinic.open_database(scratch.database_path()), QString());
    EXPECT_TRUE(clinic.run_blocked());
    EXPECT_TRUE(clinic.run_block().contains(QStringLiteral("no admin of this database has chosen it")))
        << clinic.run_block().toStdString();
    // Back on a database without accounts, whoever works there chooses.
    ASSERT_EQ(clinic.open_database(scratch.path(QStringLiteral("no-accounts.sqlite"))), QString());
    EXPECT_FALSE(clinic.run_blocked());
    // The shipped profile needs nobody's word.
    ASSERT_EQ(clinic.set_profile(testing::default_profile()), QString());
    ASSERT_EQ(clinic.open_database(scratch.database_path()), QString());
    EXPECT_FALSE(clinic.run_blocked());
}

}  // namespace
}  // namespace talus::clinic
