// talus-cli run PLAN --patient CODE --strapped --limits-confirmed --pain-before N [--side left|right]
//                  [--device sim|serial:PATH] [--db FILE] [--user NAME] [--time-scale K] [--profile FILE]
//                  [--speed PERCENT]
//
// The pre-session checklist (clinic/pre_session_checklist.hpp) as options: the foot on the platform is
// --side, else the patient's recorded injured side (no other default); --strapped and --limits-confirmed
// say the foot is strapped and the pain-free limits were confirmed today; --pain-before is the patient's
// pain now (0-10). Without them the run is refused, naming what is missing.
// Validates the plan against the device and the patient's latest pain-free range (a plan that fails is never
// run), then streams it and logs the run: the same clinic::RunService the console runs its plans through.
// Progress on stderr; the outcome as JSON on stdout. Exit 0 completed, 1 stopped or faulted, 2 bad input.
// The first SIGINT stops the run (decelerate to neutral, log, close); a second one is an emergency stop.
// SIGTERM, SIGHUP (the terminal closed) and SIGQUIT are an emergency stop at once, logged as such: their
// default would end the process and leave a moving device to its own host timeout.
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <iterator>
#include <optional>
#include <ostream>
#include <thread>

#include <QCoreApplication>
#include <nlohmann/json.hpp>

#include "argument_list.hpp"
#include "commands.hpp"
#include "database_option.hpp"
#include "plan_option.hpp"
#include "profile_option.hpp"
#include "side_option.hpp"
#include "talus/clinic/run_service.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::cli {

namespace {

volatile std::sig_atomic_t g_interrupts = 0;
volatile std::sig_atomic_t g_ending_signal = 0;  // the last SIGTERM, SIGHUP or SIGQUIT, 0 for none

void on_signal(int number) {
    if (number == SIGINT) {
        g_interrupts = g_interrupts + 1;
    } else {
        g_ending_signal = number;
    }
}

/// The signals that would otherwise end talus-cli in the middle of a run.
constexpr int kHandledSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

/// Handles kHandledSignals while it lives, and restores their previous handlers however the command ends.
class InterruptGuard {
  public:
    InterruptGuard() {
        g_interrupts = 0;
        g_ending_signal = 0;
        for (std::size_t i = 0; i < std::size(kHandledSignals); ++i) {
            previous_[i] = std::signal(kHandledSignals[i], on_signal);
        }
    }
    ~InterruptGuard() {
        for (std::size_t i = 0; i < std::size(kHandledSignals); ++i) {
            std::signal(kHandledSignals[i], previous_[i]);
        }
    }
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

  private:
    void (*previous_[std::size(kHandledSignals)])(int) = {};
};

const char* signal_name(int number) {
    switch (number) {
        case SIGTERM:
            return "SIGTERM";
        case SIGHUP:
            return "SIGHUP";
        case SIGQUIT:
            return "SIGQUIT";
        default:
            return "a signal";
    }
}

sessions::Patient find_patient(const sessions::SessionStore& store, const std::string& code) {
    if (auto patient = store.patient_by_code(code)) {
        return *patient;
    }
    throw UsageError("no patient with code '" + code + "' in " + store.file().string() +
                     " (add one with: talus-cli patients add --code " + code + ")");
}

/// The foot on the platform. Nothing is assumed for a run: mirrored for the wrong foot, a plan's eversion
/// inverts the foot, the very movement that sprained it.
kinematics::FootSide run_side(const ArgumentList& arguments, const sessions::Patient& patient) {
    const ChosenSide chosen = side_from_option(arguments, patient);
    if (chosen.source == "default") {
        throw UsageError("patient '" + patient.code +
                         "' has no injured side recorded: give --side left|right, the foot on the platform");
    }
    return chosen.side;
}

/// The checklist's answers from the options; the foot was confirmed by choosing it (run_side).
clinic::PreSessionChecklist checklist_from(const ArgumentList& arguments) {
    clinic::PreSessionChecklist checklist;
    checklist.foot_side_confirmed = true;
    checklist.foot_strapped = arguments.flag("strapped");
    checklist.limits_confirmed_today = arguments.flag("limits-confirmed");
    if (const auto pain = arguments.option("pain-before")) {
        checklist.pain_before = static_cast<int>(parse_integer(
            *pain, "--pain-before (pain now, 0-10)", sessions::kPainRatingMin, sessions::kPainRatingMax));
    }
    return checklist;
}

/// Names the options still to give, or nothing.
void require_checklist(const clinic::PreSessionChecklist& checklist) {
    std::string missing;
    for (const clinic::ChecklistItem item : clinic::missing_items(checklist)) {
        switch (item) {
            case clinic::ChecklistItem::kFootSide:
                break;  // run_side() has refused already
            case clinic::ChecklistItem::kFootStrapped:
                missing += " --strapped (the foot is strapped)";
                break;
            case clinic::ChecklistItem::kLimitsConfirmedToday:
                missing += " --limits-confirmed (the pain-free limits were confirmed today)";
                break;
            case clinic::ChecklistItem::kPainBefore:
                missing += " --pain-before N (the patient's pain now, 0-10)";
                break;
        }
    }
    if (!missing.empty()) {
        throw UsageError("the pre-session checklist is not complete; give" + missing);
    }
}

/// Says why the run did not start; nothing was sent to the device and nothing was recorded.
int refuse(const clinic::RunRefusal& refusal, CommandContext& context) {
    using Reason = clinic::RunRefusal::Reason;
    switch (refusal.reason) {
        case Reason::kPlanInvalid:
            context.err << "talus-cli run: the plan fails validation (" << refusal.report.violations.size()
                        << " violation(s)); nothing was sent to the device\n";
            for (const sessions::Violation& violation : refusal.report.violations) {
                context.err << "  " << violation.message << "\n";
            }
            return kBadInput;
        case Reason::kDeviceUnusable:
            throw UsageError(refusal.detail);
        case Reason::kPlanUnplayable:
        case Reason::kLogNotOpened:
        case Reason::kSpeedOutOfRange:
        case Reason::kChecklistIncomplete:
            // The plan's or the store's own words, naming what is wrong.
            context.err << "talus-cli run: " << refusal.detail << "\n";
            return kBadInput;
        case Reason::kDeviceBusy:
        case Reason::kAwaitingAcknowledge:  // a service of its own: nothing is latched before its first run
            break;
    }
    context.err << "talus-cli run: " << refusal.message.toStdString() << "\n";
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

nlohmann::json outcome_json(const clinic::RunEnding& ending, const std::string& device_name) {
    const device::StreamProgress& progress = ending.progress;
    return {
        {"run_id", ending.run_id},
        {"outcome", std::string(sessions::outcome_name(ending.outcome))},
        {"reason", ending.reason},
        {"device", device_name},
        {"run_time_s", progress.run_time_s},
        {"plan_time_s", progress.plan_time_s},
        {"plan_duration_s", progress.plan_duration_s},
        {"setpoints_sent", progress.setpoints_sent},
        {"feedback_received", progress.feedback_received},
        {"samples_logged", ending.samples_kept},
        {"ticks_skipped", progress.ticks_skipped},
        {"max_tick_lateness_ms", progress.max_lateness_ms},
        {"speed_percent", std::lround(progress.speed_fraction * 100.0)},
    };
}

double time_scale_from(const ArgumentList& arguments) {
    const double scale = parse_number(arguments.option_or("time-scale", "1"), "--time-scale");
    if (!(scale > 0.0) || scale > 1000.0) {
        throw UsageError("--time-scale must be above 0 and at most 1000");
    }
    return scale;
}

/// The live speed override the run starts at: a whole percentage of the plan's speed.
int speed_percent_from(const ArgumentList& arguments) {
    return static_cast<int>(parse_integer(
        arguments.option_or("speed", "100"), "--speed (percent of the plan's speed)",
        std::lround(device::kMinSpeedFraction * 100.0), std::lround(device::kMaxSpeedFraction * 100.0)));
}

}  // namespace

int run_run(const std::vector<std::string>& words, CommandContext& context) {
    const ArgumentList arguments(words, {"strapped", "limits-confirmed"});
    arguments.allow_only({"patient", "device", "db", "user", "time-scale", "profile", "side", "speed", "strapped",
                          "limits-confirmed", "pain-before"});
    const std::optional<std::string> patient_code = arguments.option("patient");
    if (!patient_code) {
        throw UsageError("--patient CODE is required: every run is logged for one patient");
    }
    const double time_scale = time_scale_from(arguments);
    const int speed_percent = speed_percent_from(arguments);
    const clinic::DeviceSetup device{QString::fromStdString(arguments.option_or("device", "sim")),
                                     profile_from_option(arguments), time_scale};
    const sessions::SessionPlan plan = plan_from_positional(arguments);
    clinic::PreSessionChecklist checklist = checklist_from(arguments);
    if (plan.patient_code && *plan.patient_code != *patient_code) {
        throw UsageError("the plan is for patient '" + *plan.patient_code + "', not '" + *patient_code + "'");
    }

    // The run service's timers and signals, QSerialPort and the streamer's QThread want a Qt application
    // object to exist.
    int qt_argc = 1;
    char qt_name[] = "talus-cli";
    char* qt_argv[] = {qt_name, nullptr};
    const QCoreApplication application(qt_argc, qt_argv);

    clinic::RunService runs;
    // Before the database, so that a device that cannot be used is said first, as a usage error.
    if (const QString problem = runs.use_device(device); !problem.isEmpty()) {
        throw UsageError(problem.toStdString());
    }
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    const sessions::Patient patient = find_patient(store, *patient_code);
    const kinematics::FootSide side = run_side(arguments, patient);
    require_checklist(checklist);

    // Before the start: a signal from here on reaches the loop below, which stops the run it started.
    const InterruptGuard interrupts;
    std::optional<clinic::RunEnding> ending;
    QObject::connect(&runs, &clinic::RunService::finished,
                     [&ending](const clinic::RunEnding& ended) { ending = ended; });
    if (const std::optional<clinic::RunRefusal> refused =
            runs.start(store,
                       clinic::RunRequest{patient, plan, std::nullopt, device, side, checklist, speed_percent})) {
        return refuse(*refused, context);
    }
    const clinic::RunInfo run = *runs.latest_run();
    ProgressPrinter printer(context.err);
    context.err << "run " << run.run_id << ": " << plan.name << " for " << patient.code << " on "
                << run.device << " (" << run.duration_s << " s at " << run.rate_hz << " Hz";
    if (time_scale != 1.0) {
        context.err << ", time scale " << time_scale;
    }
    if (speed_percent != 100) {
        context.err << ", at " << speed_percent << " % of the plan's speed";
    }
    context.err << ")\n";
    int interrupts_seen = 0;
    bool emergency_stopped = false;
    while (!ending) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        QCoreApplication::processEvents();  // the run's reports arrive as queued calls
        if (g_ending_signal != 0 && !emergency_stopped) {
            context.err << signal_name(g_ending_signal) << ": emergency stop\n";
            runs.emergency_stop();
            emergency_stopped = true;
        } else if (g_interrupts > interrupts_seen && !emergency_stopped) {
            interrupts_seen = g_interrupts;
            if (interrupts_seen == 1) {
                context.err << "interrupted: stopping (decelerating to neutral); interrupt again for an "
                               "emergency stop\n";
                runs.stop();
            } else {
                runs.emergency_stop();
                emergency_stopped = true;
            }
        }
        if (const std::optional<device::StreamProgress> progress = runs.progress()) {
            printer.print(*progress);
        }
    }
    printer.print(ending->progress, true);
    if (ending->log_problem) {
        context.err << "talus-cli run: the run log could not be written completely: " << *ending->log_problem
                    << "\n";
    }
    context.out << outcome_json(*ending, run.device).dump(2) << "\n";
    if (ending->outcome != sessions::RunOutcome::kCompleted) {
        context.err << "talus-cli run: " << sessions::outcome_name(ending->outcome) << ": " << ending->reason
                    << "\n";
        return kAnswerIsNo;
    }
    return kAnswered;
}

}  // namespace talus::cli
