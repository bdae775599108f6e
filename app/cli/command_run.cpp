// talus-cli run PLAN --patient CODE [--device sim|serial:PATH] [--db FILE] [--time-scale K] [--profile FILE]
//
// Validates the plan against the device and the patient's latest pain-free range (a plan that fails is never
// run), then streams it and logs the run. Progress on stderr; the outcome as JSON on stdout.
// Exit 0 completed, 1 stopped or faulted, 2 bad input. The first SIGINT stops the run (decelerate to
// neutral, log, close); a second one is an emergency stop.
#include <QCoreApplication>
#include <atomic>
#include <chrono>
#include <csignal>
#include <nlohmann/json.hpp>
#include <ostream>
#include <thread>

#include "argument_list.hpp"
#include "commands.hpp"
#include "database_option.hpp"
#include "plan_option.hpp"
#include "profile_option.hpp"
#include "talus/device/device_choice.hpp"
#include "talus/device/streamer.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/plan_validation.hpp"
#include "talus/sessions/run_recorder.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::cli {

namespace {

volatile std::sig_atomic_t g_interrupts = 0;
void on_interrupt(int) {
    g_interrupts = g_interrupts + 1;
}

/// Restores the previous SIGINT handler however the command ends.
class InterruptGuard {
  public:
    InterruptGuard() : previous_(std::signal(SIGINT, on_interrupt)) { g_interrupts = 0; }
    ~InterruptGuard() { std::signal(SIGINT, previous_); }

  private:
    void (*previous_)(int);
};

sessions::Patient find_patient(const sessions::SessionStore& store, const std::string& code) {
    if (auto patient = store.patient_by_code(code)) {
        return *patient;
    }
    throw UsageError("no patient with code '" + code + "' in " + store.file().string() +
                     " (add one with: talus-cli patients add --code " + code + ")");
}

sessions::ValidationOptions validation_for(const sessions::SessionStore& store,
                                           const sessions::Patient& patient) {
    sessions::ValidationOptions options;
    if (auto assessment = store.latest_assessment(patient.id)) {
        options.patient_range = assessment->pain_free;
    }
    return options;
}

/// Prints the violations and says no: the plan never reaches the device.
int reject(const sessions::ValidationReport& report, CommandContext& context) {
    context.err << "talus-cli run: the plan fails validation (" << report.violations.size()
                << " violation(s)); nothing was sent to the device\n";
    for (const sessions::Violation& violation : report.violations) {
        context.err << "  " << violation.message << "\n";
    }
    return kBadInput;
}

/// One line per change of exercise or repetition, and at most one a second otherwise.
class ProgressPrinter {
  public:
    explicit ProgressPrinter(std::ostream& err) : err_(err) {}

    void print(const device::StreamProgress& progress, bool force = false) {
        const auto now = std::chrono::steady_clock::now();
        const bool changed = progress.exercise_index != exercise_ || progress.repetition != repetition_ ||
                             progress.state != state_;
        if (!force && !changed && now - last_ < std::chrono::seconds(1)) {
            return;
        }
        last_ = now;
        exercise_ = progress.exercise_index;
        repetition_ = progress.repetition;
        state_ = progress.state;
        char line[160];
        std::snprintf(line, sizeof line, "%5.1f%%  exercise %d  repetition %s  %-10s  t=%.1f s\n",
                      100.0 * progress.fraction(), progress.exercise_index + 1,
                      progress.repetition < 0 ? "-" : std::to_string(progress.repetition + 1).c_str(),
                      device::streamer_state_name(progress.state).c_str(), progress.run_time_s);
        if (line != last_line_) {  // the final forced print may repeat the last one
            err_ << line << std::flush;
            last_line_ = line;
        }
    }

  private:
    std::ostream& err_;
    std::chrono::steady_clock::time_point last_{};
    int exercise_ = -2;
    int repetition_ = -2;
    device::StreamerState state_ = device::StreamerState::kIdle;
    std::string last_line_;
};

nlohmann::json outcome_json(const sessions::RecordedRun& recorded, const device::StreamOutcome& outcome,
                            const std::string& device_name) {
    const device::StreamProgress& progress = outcome.progress;
    return {
        {"run_id", recorded.run_id},
        {"outcome", std::string(sessions::outcome_name(outcome.outcome))},
        {"reason", outcome.reason},
        {"device", device_name},
        {"run_time_s", progress.run_time_s},
        {"plan_time_s", progress.plan_time_s},
        {"plan_duration_s", progress.plan_duration_s},
        {"setpoints_sent", progress.setpoints_sent},
        {"feedback_received", progress.feedback_received},
        {"samples_logged", recorded.samples_kept},
        {"ticks_skipped", progress.ticks_skipped},
        {"max_tick_lateness_ms", progress.max_lateness_ms},
    };
}

double time_scale_from(const ArgumentList& arguments) {
    const double scale = parse_number(arguments.option_or("time-scale", "1"), "--time-scale");
    if (!(scale > 0.0) || scale > 1000.0) {
        throw UsageError("--time-scale must be above 0 and at most 1000");
    }
    return scale;
}

}  // namespace

int run_run(const std::vector<std::string>& words, CommandContext& context) {
    const ArgumentList arguments(words);
    arguments.allow_only({"patient", "device", "db", "time-scale", "profile"});
    const std::optional<std::string> patient_code = arguments.option("patient");
    if (!patient_code) {
        throw UsageError("--patient CODE is required: every run is logged for one patient");
    }
    const double time_scale = time_scale_from(arguments);
    const std::string device_choice = arguments.option_or("device", "sim");
    const kinematics::DeviceProfile profile = profile_from_option(arguments);
    const kinematics::Mechanism mechanism = kinematics::make_mechanism(profile);
    const sessions::SessionPlan plan = plan_from_positional(arguments);
    if (plan.patient_code && *plan.patient_code != *patient_code) {
        throw UsageError("the plan is for patient '" + *plan.patient_code + "', not '" + *patient_code + "'");
    }
    std::unique_ptr<device::Driver> driver;
    try {
        driver = device::make_driver(device_choice, mechanism, time_scale);
    } catch (const std::invalid_argument& error) {
        throw UsageError(error.what());
    }

    const std::filesystem::path database = database_path_from_option(arguments);
    sessions::SessionStore store(database);
    const sessions::Patient patient = find_patient(store, *patient_code);
    const sessions::Trajectory trajectory = sessions::expand_plan(plan, mechanism);
    const sessions::ValidationReport report =
        sessions::validate_trajectory(plan, trajectory, profile, mechanism, validation_for(store, patient));
    if (!report.valid()) {
        return reject(report, context);
    }

    // QSerialPort and the streamer's QThread want a Qt application object to exist.
    int qt_argc = 1;
    char qt_name[] = "talus-cli";
    char* qt_argv[] = {qt_name, nullptr};
    const QCoreApplication application(qt_argc, qt_argv);

    sessions::NewRun new_run;
    new_run.patient_id = patient.id;
    new_run.plan_json = sessions::plan_to_json(plan);
    new_run.profile_json = kinematics::device_profile_to_json(profile);
    new_run.device = device_choice;
    sessions::RunRecorder recorder(store, new_run);
    const sessions::RunRecord& run = recorder.run();

    device::StreamerOptions options;
    options.time_scale = time_scale;
    options.glide_angular_speed_deg_s = plan.transition_speed_deg_s;
    device::Streamer streamer(*driver, trajectory, recorder.writer(), options);
    ProgressPrinter printer(context.err);
    const InterruptGuard interrupts;
    context.err << "run " << run.id << ": " << plan.name << " for " << patient.code << " on "
                << driver->name() << " (" << trajectory.duration_s() << " s at " << trajectory.rate_hz
                << " Hz";
    if (time_scale != 1.0) {
        context.err << ", time scale " << time_scale;
    }
    context.err << ")\n";
    streamer.start();
    int interrupts_seen = 0;
    while (!streamer.finished()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (g_interrupts > interrupts_seen) {
            interrupts_seen = g_interrupts;
            if (interrupts_seen == 1) {
                context.err << "interrupted: stopping (decelerating to neutral); interrupt again for an "
                               "emergency stop\n";
                streamer.stop();
            } else {
                streamer.emergency_stop();
            }
        }
        printer.print(streamer.progress());
    }
    const device::StreamOutcome outcome = streamer.wait();
    printer.print(outcome.progress, true);
    const sessions::RecordedRun recorded = recorder.finish(outcome.outcome);
    if (recorded.log_problem) {
        context.err << "talus-cli run: the run log could not be written completely: " << *recorded.log_problem
                    << "\n";
    }
    context.out << outcome_json(recorded, outcome, driver->name()).dump(2) << "\n";
    if (outcome.outcome != sessions::RunOutcome::kCompleted) {
        context.err << "talus-cli run: " << sessions::outcome_name(outcome.outcome) << ": " << outcome.reason
                    << "\n";
        return kAnswerIsNo;
    }
    return kAnswered;
}

}  // namespace talus::cli
