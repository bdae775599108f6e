#pragma once
// The clinic the console works in: its database, the device profile in use (the one place it is held) and
// the patient being treated, with the plan the composer hands to the run and the pre-session checklist's
// answers. Screens listen to its signals instead of talking to each other.
//
// What belongs to one patient goes with them: another patient (or another database, which has no patient
// chosen) drops the run plan and the checklist's answers, so that nothing set up for one patient runs for
// another. The answers also belong to one user and one start: another user (a login, a logout) and each
// start clear them.
//
// Neither the database nor the profile changes while the device can move: the RunService is asked first,
// and says why not.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QString>

#include "talus/clinic/pose_verdict.hpp"
#include "talus/clinic/pre_session_checklist.hpp"
#include "talus/clinic/wording.hpp"
#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/patient.hpp"
#include "talus/sessions/session_plan.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::clinic {

class RunService;

class Clinic : public QObject {
    Q_OBJECT
  public:
    /// Starts on the shipped default profile, with no database open. `runs` must outlive the clinic.
    explicit Clinic(const RunService& runs, QObject* parent = nullptr);
    ~Clinic() override;

    /// Opens or creates the database file (and its folder), or connects to the PostgreSQL server a
    /// postgresql:// URI names (sessions::StoreLocation::parse), its audit trail sealed (audit_trail.hpp):
    /// every change, patient selection, replay and profile change is recorded. On failure the message names
    /// the file and why, and the database that was open stays open (nothing already recorded is lost); an
    /// empty string means success. Refused while the device can move.
    ///
    /// A database with accounts has its own say on the device profile: the one its admin last chose
    /// (authorise_profile) is used; when none was chosen and the profile in use allows more than the shipped
    /// one, nothing may move (run_blocked) until an admin applies a profile.
    QString open_database(const QString& path);
    /// Null until a database is open.
    sessions::SessionStore* store() const { return store_.get(); }
    QString database_path() const { return database_path_; }

    /// Makes `profile` the one every screen and every run uses; the same profile again changes nothing.
    /// Refused (with the reason) while the device can move; an empty string means it is in use.
    QString set_profile(const kinematics::DeviceProfile& profile);
    const kinematics::DeviceProfile& profile() const { return profile_; }
    const kinematics::Mechanism& mechanism() const { return mechanism_; }
    /// An admin of the open database chose the profile in use (Settings -> Apply): recorded in its audit
    /// trail as the one it authorises (profile_authorisation.hpp), which is in force whenever it is opened
    /// again, whatever database was open before. Nothing when nobody or a therapist acts, on a database
    /// without accounts, or when that profile is the one it authorises already.
    void authorise_profile();
    /// Why the database and the profile cannot change now; empty when they can.
    QString why_settings_must_wait() const;
    /// The id of the run the device is playing now, for the screens that list runs (the store alone
    /// cannot tell a run in progress from one a crash left without an outcome).
    std::optional<std::int64_t> run_in_progress() const;

    /// Why nothing may home the device or start a run; empty when nothing stands in the way. Set when the
    /// console fell back to the built-in profile because the saved one no longer loads: planning with a
    /// geometry nobody chose is harmless, moving a real platform with it is not. Choosing a profile in
    /// Settings clears it.
    void set_run_block(Wording why);
    bool run_blocked() const { return static_cast<bool>(run_block_); }
    /// Why, worded in the language of the moment; empty when nothing blocks.
    QString run_block() const { return run_block_ ? run_block_() : QString(); }

    /// The patient every screen works for; nullopt when none is chosen.
    const std::optional<sessions::Patient>& patient() const { return patient_; }
    void select_patient(std::optional<std::int64_t> patient_id);
    /// The foot plans are previewed and checked for: the chosen patient's injured side, else the right foot
    /// (the one the platform's drawings show). A run is mirrored for the foot the clinician confirms on the
    /// Run screen (RunRequest::side), which starts from this one.
    kinematics::FootSide planning_side() const;
    /// The chosen patient's latest pain-free range, which narrows every plan's allowed range.
    std::optional<kinematics::RangeOfMotion> patient_range() const;
    /// The chosen patient's own height of the ankle's axis above the foot plate, when they have one
    /// (sessions::ValidationOptions::ankle_axis_height_m).
    std::optional<double> patient_ankle_axis_height_m() const;
    /// The height the ankle's axis is drawn and checked at: the patient's, else the profile's.
    double ankle_axis_height_m() const;
    /// The limits a previewed pose is judged against: the profile's clinical range and the patient's
    /// pain-free range (judge_pose).
    PoseLimits pose_limits() const;

    /// The plan the composer hands to the run screen (validated again before anything moves), with its id
    /// in the store when it was saved there.
    void set_run_plan(const sessions::SessionPlan& plan, std::optional<std::int64_t> stored_plan_id);
    const std::optional<sessions::SessionPlan>& run_plan() const { return run_plan_; }
    std::optional<std::int64_t> run_plan_id() const { return run_plan_id_; }

    /// The pre-session checklist as the clinician answered it at the platform (strapped, limits confirmed
    /// today, pain before) for this patient, this user and the next start; the foot on the platform is the
    /// Run screen's own choice and is not kept here (foot_side_confirmed stays false).
    const PreSessionChecklist& checklist_answers() const { return checklist_; }
    void answer_checklist(const PreSessionChecklist& answers);
    /// Who works on the console now (the console's session says; none: nobody, or a database without
    /// accounts). Another user than before clears the checklist's answers.
    void set_user(std::optional<std::int64_t> user_id);

    /// A note for the next run's events (a looser profile confirmed); kept until a run takes them.
    void note_for_next_run(sessions::RunEvent note);
    const std::vector<sessions::RunEvent>& notes_for_next_run() const { return notes_for_next_run_; }
    /// A run started with the notes and the checklist's answers: the notes are in its events now, and the
    /// next run is asked the checklist again.
    void run_started();

    /// Asks for a run to be replayed (the console brings its replay screen forward).
    void request_replay(std::int64_t run_id);

    /// Whoever changed the database says so, so that the others refresh what they show.
    void notify_patients_changed();
    void notify_assessments_changed();
    void notify_runs_changed();

  signals:
    void database_changed();
    void profile_changed();
    void run_block_changed();
    void patient_changed();
    void patients_changed();
    void assessments_changed();
    void runs_changed();
    void run_plan_changed();
    void checklist_changed();
    void replay_requested(std::int64_t run_id);

  private:
    void use_profile(const kinematics::DeviceProfile& profile);
    /// open_database: the profile the database authorises, or the run block when it authorises none.
    void hold_to_the_authorised_profile();
    /// Another patient (or none): what was set up for the one before goes.
    void forget_what_was_the_patients();
    void clear_checklist();
    /// Appends to the audit trail of the open database (sealed when it is opened).
    void audit(const sessions::NewAuditEntry& entry);

    const RunService& runs_;
    std::unique_ptr<sessions::SessionStore> store_;
    QString database_path_;
    kinematics::DeviceProfile profile_;
    kinematics::Mechanism mechanism_;
    Wording run_block_;
    std::optional<sessions::Patient> patient_;
    std::optional<sessions::SessionPlan> run_plan_;
    std::optional<std::int64_t> run_plan_id_;
    std::vector<sessions::RunEvent> notes_for_next_run_;
    PreSessionChecklist checklist_;
    std::optional<std::int64_t> user_id_;
    /// The profile the open database authorises, as last read or recorded.
    std::optional<kinematics::DeviceProfile> authorised_;
    /// The run block is hold_to_the_authorised_profile's (the profile was chosen by nobody with the right).
    bool blocked_as_unauthorised_ = false;
};

}  // namespace talus::clinic
