#include "talus/clinic/clinic.hpp"

#include <exception>

#include <QtGlobal>

#include "talus/clinic/audit_trail.hpp"
#include "talus/clinic/profile_authorisation.hpp"
#include "talus/clinic/profile_loosening.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/resources/embedded_resources.hpp"

namespace talus::clinic {

Clinic::Clinic(const RunService& runs, QObject* parent) : QObject(parent), runs_(runs) {
    // The shipped default profile, so that nobody ever sees an empty mechanism.
    use_profile(kinematics::parse_device_profile(resources::default_device_profile_json()));
}

Clinic::~Clinic() = default;

QString Clinic::why_settings_must_wait() const {
    return runs_.why_clinic_must_wait();
}

std::optional<std::int64_t> Clinic::run_in_progress() const {
    if (!runs_.running() || !runs_.latest_run()) {
        return std::nullopt;
    }
    return runs_.latest_run()->run_id;
}

QString Clinic::open_database(const QString& path) {
    if (const QString why = why_settings_must_wait(); !why.isEmpty()) {
        return tr("The database cannot change now: %1.").arg(why);
    }
    // The store makes the folders it needs itself, owner-only (0700), as health data's folders must be. A
    // postgresql:// URI is a server (store_location.hpp); its password is never shown.
    try {
        auto opened =
            std::make_unique<sessions::SessionStore>(sessions::StoreLocation::parse(path.toStdString()));
        seal_audit_trail(*opened);
        store_ = std::move(opened);
        database_path_ = path;
    } catch (const std::exception& error) {
        const QString shown = QString::fromStdString(sessions::uri_without_password(path.toStdString()));
        return tr("The database %1 cannot be opened: %2").arg(shown, QString::fromStdString(error.what()));
    }
    patient_.reset();
    forget_what_was_the_patients();
    emit database_changed();
    emit patient_changed();
    emit patients_changed();
    emit runs_changed();
    hold_to_the_authorised_profile();
    return {};
}

void Clinic::hold_to_the_authorised_profile() {
    authorised_.reset();
    const bool has_accounts = store_->user_count() > 0;
    if (has_accounts) {
        try {
            authorised_ = authorised_profile(*store_);
        } catch (const std::exception& error) {
            qWarning("talus: the device profile this database authorises could not be read: %s",
                     error.what());
        }
    }
    if (!has_accounts || authorised_) {
        if (authorised_ && !(*authorised_ == profile_)) {
            use_profile(*authorised_);  // its admin's choice, whatever the database before allowed
        }
        if (blocked_as_unauthorised_ || authorised_) {
            blocked_as_unauthorised_ = false;
            set_run_block({});
        }
        return;
    }
    const kinematics::DeviceProfile shipped =
        kinematics::parse_device_profile(resources::default_device_profile_json());
    if (looser_limits(shipped, profile_).empty()) {
        return;  // nothing beyond the shipped limits: no admin's word is needed for it
    }
    blocked_as_unauthorised_ = true;
    set_run_block([name = QString::fromStdString(profile_.name)] {
        return tr("The device profile %1 allows more than the shipped one, and no admin of this database has "
                  "chosen it. Nothing moves until an admin applies a device profile in Settings.")
            .arg(name);
    });
}

void Clinic::authorise_profile() {
    if (!store_ || store_->user_count() == 0 || authorised_ == profile_) {
        return;
    }
    try {
        if (record_authorised_profile(*store_, profile_)) {
            authorised_ = profile_;
        }
    } catch (const std::exception& error) {
        qWarning("talus: the device profile could not be recorded as authorised: %s", error.what());
    }
}

QString Clinic::set_profile(const kinematics::DeviceProfile& profile) {
    if (profile == profile_) {
        return {};
    }
    if (const QString why = why_settings_must_wait(); !why.isEmpty()) {
        return tr("The device profile cannot change now: %1.").arg(why);
    }
    use_profile(profile);
    return {};
}

void Clinic::use_profile(const kinematics::DeviceProfile& profile) {
    if (store_) {
        audit({"profile_changed", std::nullopt, "device profile " + profile.name + " in use"});
    }
    profile_ = profile;
    mechanism_ = kinematics::make_mechanism(profile);
    emit profile_changed();
}

void Clinic::set_run_block(Wording why) {
    if (!why) {
        blocked_as_unauthorised_ = false;
    }
    if (!why && !run_block_) {
        return;
    }
    run_block_ = std::move(why);
    emit run_block_changed();
}

void Clinic::select_patient(std::optional<std::int64_t> patient_id) {
    std::optional<sessions::Patient> chosen;
    if (patient_id && store_) {
        chosen = store_->patient(*patient_id);
    }
    const bool same = chosen.has_value() == patient_.has_value() && (!chosen || chosen->id == patient_->id);
    if (!same && chosen) {
        audit({"patient_read", chosen->code, "selected in the console"});
    }
    patient_ = std::move(chosen);
    if (!same) {
        forget_what_was_the_patients();
        emit patient_changed();
    }
}

void Clinic::forget_what_was_the_patients() {
    // A plan handed to the run was checked and set up for the patient then chosen (their range, their
    // foot), and the checklist was answered at the platform for them.
    if (run_plan_) {
        run_plan_.reset();
        run_plan_id_.reset();
        emit run_plan_changed();
    }
    clear_checklist();
}

void Clinic::answer_checklist(const PreSessionChecklist& answers) {
    PreSessionChecklist kept = answers;
    kept.foot_side_confirmed = false;  // the Run screen's foot choice, not kept here
    if (kept.foot_strapped == checklist_.foot_strapped &&
        kept.limits_confirmed_today == checklist_.limits_confirmed_today &&
        kept.pain_before == checklist_.pain_before) {
        return;
    }
    checklist_ = kept;
    emit checklist_changed();
}

void Clinic::clear_checklist() {
    answer_checklist(PreSessionChecklist{});
}

void Clinic::set_user(std::optional<std::int64_t> user_id) {
    if (user_id == user_id_) {
        return;  // the same user back after a lock goes on where they left off
    }
    user_id_ = user_id;
    clear_checklist();  // answered by someone else, for their start
}

void Clinic::run_started() {
    notes_for_next_run_.clear();
    clear_checklist();
}

std::optional<kinematics::RangeOfMotion> Clinic::patient_range() const {
    if (!patient_ || !store_) {
        return std::nullopt;
    }
    const std::optional<sessions::RomAssessment> latest = store_->latest_assessment(patient_->id);
    if (!latest) {
        return std::nullopt;
    }
    return latest->pain_free;
}

std::optional<double> Clinic::patient_ankle_axis_height_m() const {
    return patient_ ? patient_->ankle_axis_height_m : std::nullopt;
}

double Clinic::ankle_axis_height_m() const {
    return patient_ankle_axis_height_m().value_or(profile_.effective_ankle_axis_height_m());
}

kinematics::FootSide Clinic::planning_side() const {
    return patient_ && patient_->injured_side ? *patient_->injured_side : kinematics::FootSide::kRight;
}

PoseLimits Clinic::pose_limits() const {
    PoseLimits limits;
    limits.clinical_range = profile_.clinical_range();
    limits.pain_free = patient_range();
    return limits;
}

void Clinic::set_run_plan(const sessions::SessionPlan& plan, std::optional<std::int64_t> stored_plan_id) {
    run_plan_ = plan;
    run_plan_id_ = stored_plan_id;
    emit run_plan_changed();
}

void Clinic::note_for_next_run(sessions::RunEvent note) {
    notes_for_next_run_.push_back(std::move(note));
}

void Clinic::request_replay(std::int64_t run_id) {
    if (store_) {
        if (const auto run = store_->run(run_id)) {
            audit({"patient_read", run->patient_code, "replay of run " + std::to_string(run_id)});
        }
    }
    emit replay_requested(run_id);
}

void Clinic::audit(const sessions::NewAuditEntry& entry) {
    try {
        if (store_ && store_->audits()) {
            store_->record_audit(entry);
        }
    } catch (const std::exception& error) {
        // The screen's action goes on (a patient cannot be left unselected in mid-treatment), but the
        // failure is said where the console logs.
        qWarning("talus: the audit trail could not record %s: %s", entry.action.c_str(), error.what());
    }
}

void Clinic::notify_patients_changed() {
    if (patient_ && store_) {
        patient_ = store_->patient(patient_->id);
    }
    emit patients_changed();
}

void Clinic::notify_assessments_changed() {
    emit assessments_changed();
}

void Clinic::notify_runs_changed() {
    emit runs_changed();
}

}  // namespace talus::clinic
