// talus-cli patients: add a patient, list them, rename one, edit their ankle axis height, record a pain-free
// range, record pain ratings for a run, set the pain stop rule, record a CAIT questionnaire, show progress.
#include <array>
#include <limits>
#include <optional>
#include <ostream>

#include "argument_list.hpp"
#include "commands.hpp"
#include "database_option.hpp"
#include "store_json.hpp"
#include "talus/sessions/cait.hpp"
#include "talus/sessions/patient_progress.hpp"

namespace talus::cli {
namespace {

constexpr int kOldestBirthYear = 1900;
constexpr int kNewestBirthYear = 2100;

std::vector<std::string> after_action(const ArgumentList& arguments) {
    const auto& positionals = arguments.positionals();
    if (positionals.size() > 1) {
        throw UsageError("unexpected argument '" + positionals[1] + "'");
    }
    return positionals;
}

sessions::Patient existing_patient(const sessions::SessionStore& store, const ArgumentList& arguments) {
    const auto code = arguments.option("code");
    if (!code) {
        throw UsageError("--code is required: which patient?");
    }
    const auto patient = store.patient_by_code(*code);
    if (!patient) {
        throw UsageError("no patient with code '" + *code + "' in " + store.file().string());
    }
    return *patient;
}

/// --ankle-axis-height-cm CM: the patient's ankle axis above the foot plate, in centimetres as the console
/// shows it; "profile" clears it (the device profile's is used). Absent: nothing said.
std::optional<std::optional<double>> ankle_axis_height_option(const ArgumentList& arguments) {
    const auto text = arguments.option("ankle-axis-height-cm");
    if (!text) {
        return std::nullopt;
    }
    if (*text == "profile") {
        return std::optional<double>();
    }
    const double height_m = parse_number(*text, "--ankle-axis-height-cm") / 100.0;
    if (const auto problem = sessions::ankle_axis_height_problem(height_m)) {
        throw UsageError("--ankle-axis-height-cm " + *problem + " (or 'profile' for the device's)");
    }
    return std::optional<double>(height_m);
}

int add(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only(
        {"db", "user", "code", "name", "birth-year", "sport", "side", "notes", "ankle-axis-height-cm"});
    sessions::NewPatient patient;
    patient.code = arguments.option_or("code", "");
    if (patient.code.empty()) {
        throw UsageError("--code is required (the patient's pseudonymous code)");
    }
    patient.name = arguments.option_or("name", "");
    if (const auto year = arguments.option("birth-year")) {
        patient.birth_year =
            static_cast<int>(parse_integer(*year, "--birth-year", kOldestBirthYear, kNewestBirthYear));
    }
    patient.sport = arguments.option_or("sport", "");
    if (const auto side = arguments.option("side")) {
        patient.injured_side = sessions::side_from_name(*side);
        if (!patient.injured_side) {
            throw UsageError("--side must be left or right, got '" + *side + "'");
        }
    }
    patient.notes = arguments.option_or("notes", "");
    if (const auto height = ankle_axis_height_option(arguments)) {
        patient.ankle_axis_height_m = *height;
    }
    sessions::SessionStore store = open_database_as_user(arguments, context.err, MissingDatabase::kCreate);
    context.out << to_json(store.add_patient(patient)).dump(2) << "\n";
    return kAnswered;
}

/// A patient as JSON; text an older talus stored that was not UTF-8 is shown repaired, and named.
nlohmann::json patient_json(const sessions::Patient& patient) {
    nlohmann::json out = to_json(patient);
    if (!patient.repaired_fields.empty()) {
        out["text_repaired"] = patient.repaired_fields;
    }
    return out;
}

int list(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "user"});
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    nlohmann::json out = nlohmann::json::array();
    int repaired = 0;
    for (const sessions::Patient& patient : store.patients()) {
        out.push_back(patient_json(patient));
        repaired += patient.repaired_fields.empty() ? 0 : 1;
    }
    audit_read(store, std::nullopt, "patients list: " + std::to_string(out.size()) + " patients");
    context.out << out.dump(2) << "\n";
    if (repaired > 0) {
        context.err
            << "talus-cli patients list: note: " << repaired
            << " patient(s) hold text that is not valid UTF-8 (written by an older talus); it is shown "
               "with U+FFFD replacement characters, and text_repaired names the fields. Edit them to "
               "fix it (talus-cli patients rename for a code).\n";
    }
    return kAnswered;
}

int rename(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "user", "code", "to"});
    const auto to = arguments.option("to");
    if (!to) {
        throw UsageError("--to NEW-CODE is required: the patient's new code");
    }
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    sessions::Patient patient = existing_patient(store, arguments);
    patient.code = *to;
    store.update_patient(patient);
    context.out << patient_json(*store.patient(patient.id)).dump(2) << "\n";
    return kAnswered;
}

/// patients edit --code C --ankle-axis-height-cm CM|profile: what a patient has besides their code.
int edit(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "user", "code", "ankle-axis-height-cm"});
    const auto height = ankle_axis_height_option(arguments);
    if (!height) {
        throw UsageError("--ankle-axis-height-cm CM|profile is required: what to change");
    }
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    sessions::Patient patient = existing_patient(store, arguments);
    patient.ankle_axis_height_m = *height;
    store.update_patient(patient);
    context.out << patient_json(*store.patient(patient.id)).dump(2) << "\n";
    return kAnswered;
}

int assess(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "user", "code", "rom", "notes"});
    const auto rom = arguments.option("rom");
    if (!rom) {
        throw UsageError("--rom psi_lo,psi_hi,theta_lo,theta_hi,phi_lo,phi_hi is required (degrees)");
    }
    const std::vector<double> values = parse_number_list(*rom, 6, "--rom");
    for (int axis = 0; axis < 3; ++axis) {
        if (values[2 * axis] > values[2 * axis + 1]) {
            throw UsageError("--rom: each low end must not be above its high end");
        }
    }
    const kinematics::RangeOfMotion range{
        {values[0], values[1]}, {values[2], values[3]}, {values[4], values[5]}};
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    const sessions::Patient patient = existing_patient(store, arguments);
    context.out << to_json(store.add_assessment(patient.id, range, arguments.option_or("notes", ""))).dump(2)
                << "\n";
    return kAnswered;
}

std::optional<int> pain_option(const ArgumentList& arguments, const std::string& name) {
    const auto text = arguments.option(name);
    if (!text) {
        return std::nullopt;
    }
    return static_cast<int>(parse_integer(*text, "--" + name + " (pain, the numeric rating scale)",
                                          sessions::kPainRatingMin, sessions::kPainRatingMax));
}

/// patients pain --code C --run ID [--before N] [--after N]: the run's ratings, either or both.
int pain(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "code", "run", "before", "after"});
    const auto run_text = arguments.option("run");
    if (!run_text) {
        throw UsageError("--run ID is required: which run of the patient (talus-cli runs list)?");
    }
    const std::int64_t run_id = parse_integer(*run_text, "--run", 1, std::numeric_limits<long>::max());
    const sessions::PainRatings ratings{pain_option(arguments, "before"), pain_option(arguments, "after")};
    if (!ratings.before && !ratings.after) {
        throw UsageError("give --before N, --after N or both (pain 0-10)");
    }
    sessions::SessionStore store = open_database(arguments, context.err);
    const sessions::Patient patient = existing_patient(store, arguments);
    store.record_pain(patient.id, run_id, ratings);
    const sessions::PainRatings stored = store.pain_ratings(run_id);
    const auto value = [](const std::optional<int>& rating) {
        return rating ? nlohmann::json(*rating) : nlohmann::json();
    };
    context.out << nlohmann::json{{"run_id", run_id},
                                  {"patient", patient.code},
                                  {"pain_before", value(stored.before)},
                                  {"pain_after", value(stored.after)}}
                       .dump(2)
                << "\n";
    return kAnswered;
}

/// patients pain-rule --code C --stop-at N|none: stop the session when pain reaches N.
int pain_rule(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "code", "stop-at"});
    const auto text = arguments.option("stop-at");
    if (!text) {
        throw UsageError("--stop-at N (1-10) or --stop-at none is required");
    }
    std::optional<int> stop_at;
    if (*text != "none") {
        stop_at = static_cast<int>(parse_integer(*text, "--stop-at (a pain rating, or none)",
                                                 sessions::kPainStopRuleMin, sessions::kPainRatingMax));
    }
    sessions::SessionStore store = open_database(arguments, context.err);
    const sessions::Patient patient = existing_patient(store, arguments);
    store.set_pain_stop_rule(patient.id, stop_at);
    context.out << nlohmann::json{{"patient", patient.code},
                                  {"pain_stop_rule", stop_at ? nlohmann::json(*stop_at) : nlohmann::json()}}
                       .dump(2)
                << "\n";
    return kAnswered;
}

/// --answers: nine scores as the form prints them beside each statement.
sessions::CaitAnswers cait_answers_option(const ArgumentList& arguments) {
    const auto text = arguments.option("answers");
    if (!text) {
        throw UsageError(
            "--answers s1,...,s9 is required: each item's score as printed beside the chosen "
            "statement (item 1: 0-5, items 2 and 7: 0-4, items 3, 4, 6, 8 and 9: 0-3, item 5: 0-2)");
    }
    const std::vector<double> values = parse_number_list(*text, sessions::kCaitItemCount, "--answers");
    std::array<int, sessions::kCaitItemCount> scores{};
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (values[i] != static_cast<double>(static_cast<int>(values[i]))) {
            throw UsageError("--answers: item " + std::to_string(i + 1) + " must be a whole score, got " +
                             std::to_string(values[i]));
        }
        scores[i] = static_cast<int>(values[i]);
    }
    std::string problem;
    const auto answers = sessions::cait_answers_from_scores(scores, &problem);
    if (!answers) {
        throw UsageError("--answers: " + problem);
    }
    return *answers;
}

/// patients cait --code C --side left|right --answers s1,...,s9 [--notes TEXT]
int cait(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "code", "side", "answers", "notes"});
    const auto side_text = arguments.option("side");
    if (!side_text) {
        throw UsageError("--side left|right is required: which ankle the questionnaire is about");
    }
    const auto side = sessions::side_from_name(*side_text);
    if (!side) {
        throw UsageError("--side must be left or right, got '" + *side_text + "'");
    }
    sessions::NewCaitRecord record;
    record.side = *side;
    record.answers = cait_answers_option(arguments);
    record.notes = arguments.option_or("notes", "");
    sessions::SessionStore store = open_database(arguments, context.err);
    const sessions::Patient patient = existing_patient(store, arguments);
    const sessions::CaitRecord stored = store.add_cait(patient.id, record);
    context.out << nlohmann::json{{"id", stored.id},
                                  {"patient", patient.code},
                                  {"date", stored.assessed_at},
                                  {"side", std::string(sessions::side_name(stored.side))},
                                  {"score", stored.score},
                                  {"answers", sessions::cait_item_scores(stored.answers)},
                                  {"instability_suggested", stored.score <= sessions::kCaitInstabilityAtMost}}
                       .dump(2)
                << "\n";
    return kAnswered;
}

int progress(const ArgumentList& arguments, CommandContext& context) {
    arguments.allow_only({"db", "user", "code"});
    sessions::SessionStore store = open_database_as_user(arguments, context.err);
    const sessions::Patient patient = existing_patient(store, arguments);
    audit_read(store, patient.code, "patients progress");
    context.out << sessions::patient_progress_to_json(sessions::patient_progress(store, patient.id));
    return kAnswered;
}

}  // namespace

int run_patients(const std::vector<std::string>& words, CommandContext& context) {
    const ArgumentList arguments(words);
    const std::vector<std::string> action = after_action(arguments);
    if (action.empty()) {
        throw UsageError("which action? add, list, rename, edit, assess, pain, pain-rule, cait or progress");
    }
    if (action.front() == "add") {
        return add(arguments, context);
    }
    if (action.front() == "list") {
        return list(arguments, context);
    }
    if (action.front() == "rename") {
        return rename(arguments, context);
    }
    if (action.front() == "edit") {
        return edit(arguments, context);
    }
    if (action.front() == "assess") {
        return assess(arguments, context);
    }
    if (action.front() == "pain") {
        return pain(arguments, context);
    }
    if (action.front() == "pain-rule") {
        return pain_rule(arguments, context);
    }
    if (action.front() == "cait") {
        return cait(arguments, context);
    }
    if (action.front() == "progress") {
        return progress(arguments, context);
    }
    throw UsageError("unknown action '" + action.front() +
                     "' (add, list, rename, edit, assess, pain, pain-rule, cait or progress)");
}

}  // namespace talus::cli
