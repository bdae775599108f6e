// A run's events in the clinician's language: every code the streamer and the clinic log is worded from its
// args, in English and in Spanish alike; an event without a code, with a code this console does not know or
// with args it cannot read keeps its logged message; a jog's end, logged in the platform's angles, is said
// for the foot on the platform.
#include "common/event_wording.hpp"

#include <QTranslator>
#include <QtTest>

#include "common/run_wording.hpp"
#include "support/ui_test_support.hpp"
#include "talus/sessions/run_event_code.hpp"

using talus::kinematics::FootSide;
using talus::sessions::EventKind;
using talus::sessions::RunEvent;
using talus::ui::event_words;
namespace code = talus::sessions::event_code;

namespace {

RunEvent coded(std::string_view name, talus::sessions::EventArgs args) {
    return RunEvent{1.0, EventKind::kNote, "the English message of " + std::string(name), std::string(name),
                    std::move(args)};
}

/// One event of every code, with the args its producer gives it.
std::vector<RunEvent> one_of_each_code() {
    return {
        coded(code::kSpeedAtStart, {{"percent", "80"}}),
        coded(code::kSpeedChanged, {{"percent", "60"}, {"was_percent", "80"}, {"plan_time_s", "65.5"}}),
        coded(code::kPausedAt, {{"plan_time_s", "12"}}),
        coded(code::kResumedAt, {{"plan_time_s", "20"}}),
        coded(code::kStoppedByUser, {}),
        coded(code::kStoppedByUser, {{"before_motion", "yes"}}),
        coded(code::kStoppedLogFailure, {{"error", "disk full"}}),
        coded(code::kStoppedAtNeutral, {}),
        coded(code::kCompleted, {}),
        coded(code::kEmergencyStopByUser, {}),
        coded(code::kDeviceFault, {{"reason", "actuator 2 stalled"}}),
        coded(code::kDeviceFault, {{"reason", "leg 2 measured 0.271 m, 0.004 m from its setpoint"},
                                   {"cause", "not_following"},
                                   {"actuator", "2"},
                                   {"error_mm", "4"},
                                   {"bound_mm", "3"}}),
        coded(code::kDeviceFault, {{"reason", "latched faults"},
                                   {"cause", "device_faults"},
                                   {"fault_bits", "actuator_stall, hardware_stop"}}),
        coded(code::kDeviceFault,
              {{"reason", "no feedback"}, {"cause", "no_answer"}, {"waited_ms", "240"}, {"bound_ms", "200"}}),
        coded(code::kDeviceFault, {{"reason", "safety limiter halted the device"}, {"cause", "limiter"}}),
        coded(code::kDeviceFault, {{"reason", "the link closed"}, {"cause", "link"}}),
        coded(code::kJogEndedBeforeStart, {}),
        coded(code::kJogEndedAt, {{"psi_deg", "0"}, {"theta_deg", "12"}, {"phi_deg", "3"}}),
        coded(code::kFootOnPlatform, {{"side", "left"}}),
        coded(code::kFootNotInjuredSide, {{"side", "left"}, {"injured_side", "right"}}),
        coded(code::kChecklist, {{"side", "right"},
                                 {"side_confirmed", "yes"},
                                 {"strapped", "yes"},
                                 {"limits_confirmed", "no"},
                                 {"pain_before", "2"}}),
        coded(code::kPainBeforeNotStored, {{"error", "locked"}}),
        coded(code::kPainPressed, {{"commanded_abduction_deg", "0"},
                                   {"commanded_dorsiflexion_deg", "12"},
                                   {"commanded_eversion_deg", "0"}}),
        coded(code::kPainRated, {{"rating", "4"}}),
        coded(code::kPainStopRuleReached, {{"rating", "7"}, {"stop_at", "6"}}),
        coded(code::kProfileLoosened, {{"from", "default"}, {"to", "loose"}, {"looser", "2"}}),
        coded(code::kJogStarted, {{"speed_deg_s", "5"}, {"side", "right"}}),
        coded(code::kRangeMarked, {{"direction", "plantarflexion"}, {"angle_deg", "-18.5"}}),
        coded(code::kNotStartedLogUnavailable, {{"error", "read-only"}}),
        coded(code::kHaltedAsTheProgramClosed, {}),
    };
}

}  // namespace

class EventWordingTest : public QObject {
    Q_OBJECT
  private slots:
    void every_code_is_worded_from_its_args_in_either_language() {
        QTranslator spanish;
        QVERIFY(spanish.load(QStringLiteral(":/i18n/talus_es.qm")));
        for (const RunEvent& event : one_of_each_code()) {
            const QString english = event_words(event, FootSide::kRight);
            QCoreApplication::installTranslator(&spanish);
            const QString in_spanish = event_words(event, FootSide::kRight);
            QCoreApplication::removeTranslator(&spanish);
            const QString message = QString::fromStdString(event.message);
            QVERIFY2(english != message && !english.isEmpty(), qPrintable(message));
            QVERIFY2(in_spanish != english && in_spanish != message, qPrintable(english));
        }
    }

    void the_words_say_the_args() {
        const auto words = [](const RunEvent& event) { return event_words(event, FootSide::kRight); };
        const std::vector<RunEvent> events = one_of_each_code();
        QCOMPARE(words(events[1]),
                 QStringLiteral("Speed set to 60 % of the plan's (was 80 %) at 1:06 of the plan."));
        QVERIFY2(words(events[10]).contains(QStringLiteral("actuator 2 stalled")),
                 qPrintable(words(events[10])));
        QCOMPARE(words(events[24]),
                 QStringLiteral("Pain 7/10 reaches the patient's stop rule (6/10): the session is stopped."));
        QCOMPARE(words(events[27]),
                 QStringLiteral("Range marked: plantarflexion stops at -18.5° (measured)."));
    }

    void a_fault_is_said_by_its_cause_with_its_numbers() {
        const auto words = [](const talus::sessions::EventArgs& fault) {
            return talus::ui::fault_words(fault);
        };
        QCOMPARE(
            words({{"cause", "not_following"}, {"actuator", "2"}, {"error_mm", "4.25"}, {"bound_mm", "3"}}),
            QStringLiteral("actuator 2 did not follow its command: 4.3 mm off (the bound is 3.0 mm), a "
                           "stalled actuator or a drifting sensor"));
        QCOMPARE(words({{"cause", "device_faults"}, {"fault_bits", "actuator_stall, hardware_stop"}}),
                 QStringLiteral("the device reported an actuator stalled; the hardware stop button"));
        QCOMPARE(
            words({{"cause", "motion_not_followed"},
                   {"actuator", "1"},
                   {"commanded_mm", "1.62"},
                   {"followed_percent", "3.4"}}),
            QStringLiteral("actuator 1 made 3 % of the 1.6 mm it was commanded to move: the platform did "
                           "not follow the motion"));
        QCOMPARE(words({{"cause", "not_settled"}, {"waited_ms", "230"}, {"bound_ms", "200"}}),
                 QStringLiteral("the device did not say it holds at the end of the motion within 200 ms"));
        QCOMPARE(
            words({{"cause", "halt_unconfirmed"}, {"why", "not_halted"}, {"state", "moving"}}),
            QStringLiteral("THE DEVICE DID NOT CONFIRM THAT IT STOPPED: it answered the stop saying it is "
                           "moving"));
        QCOMPARE(words({{"cause", "halt_unconfirmed"}, {"why", "no_answer"}, {"bound_ms", "100"}}),
                 QStringLiteral(
                     "THE DEVICE DID NOT CONFIRM THAT IT STOPPED: no answer to the stop within 100 ms"));
        QVERIFY(words({{"cause", "a_cause_from_a_newer_console"}}).isEmpty());
        QVERIFY(words({}).isEmpty());  // no cause: the reason is said
        QVERIFY(words({{"cause", "not_following"}, {"actuator", "2"}}).isEmpty());  // numbers missing
    }

    void a_halt_the_device_did_not_confirm_is_never_said_to_have_halted_the_platform() {
        talus::clinic::RunEnding ending;
        ending.outcome = talus::sessions::RunOutcome::kDeviceFault;
        ending.reason = "the device did not confirm the emergency stop (...): use the hardware stop";
        ending.progress.plan_time_s = 12.0;
        ending.fault = {{"cause", "halt_unconfirmed"},
                        {"why", "no_answer"},
                        {"bound_ms", "100"},
                        {"halted_for", "emergency_stop"},
                        {"reason", ending.reason}};
        QVERIFY(ending.halt_unconfirmed());
        const QString worded = talus::ui::ending_what_happened(ending);
        QVERIFY2(worded.contains(QStringLiteral("DID NOT CONFIRM THAT IT STOPPED")), qPrintable(worded));
        QVERIFY2(worded.contains(QStringLiteral("hardware emergency stop")), qPrintable(worded));
        QVERIFY2(!worded.contains(QStringLiteral("was halted")), qPrintable(worded));
        talus::sessions::RunEvent event;
        event.kind = talus::sessions::EventKind::kFault;
        event.code = std::string(talus::sessions::event_code::kDeviceFault);
        event.args = ending.fault;
        event.message = ending.reason;
        const QString event_words = talus::ui::event_words(event, talus::kinematics::FootSide::kRight);
        QVERIFY2(event_words.contains(QStringLiteral("hardware emergency stop")), qPrintable(event_words));
        QVERIFY2(!event_words.contains(QStringLiteral("was halted")), qPrintable(event_words));
    }

    void a_run_ending_in_a_fault_says_its_cause_or_else_the_device_layers_words() {
        talus::clinic::RunEnding ending;
        ending.outcome = talus::sessions::RunOutcome::kDeviceFault;
        ending.reason = "leg 2 measured 0.271234 m, 0.004250 m from its setpoint 0.275484 m";
        ending.progress.plan_time_s = 65.0;
        ending.fault = {
            {"cause", "not_following"}, {"actuator", "2"}, {"error_mm", "4.25"}, {"bound_mm", "3"}};
        const QString worded = talus::ui::ending_what_happened(ending);
        QVERIFY2(worded.contains(QStringLiteral("actuator 2 did not follow its command")),
                 qPrintable(worded));
        QVERIFY2(!worded.contains(QStringLiteral("0.271234")), qPrintable(worded));
        ending.fault.clear();  // a fault this console cannot word: the device layer's words, not nothing
        QVERIFY2(talus::ui::ending_what_happened(ending).contains(QStringLiteral("0.271234")),
                 qPrintable(talus::ui::ending_what_happened(ending)));
    }

    void a_jog_end_is_said_for_the_foot_on_the_platform() {
        // The platform's +phi is a right foot's eversion and a left foot's inversion.
        const RunEvent ended =
            coded(code::kJogEndedAt, {{"psi_deg", "0"}, {"theta_deg", "0"}, {"phi_deg", "5"}});
        QVERIFY2(event_words(ended, FootSide::kRight).contains(QStringLiteral("5.0° eversion")),
                 qPrintable(event_words(ended, FootSide::kRight)));
        QVERIFY2(event_words(ended, FootSide::kLeft).contains(QStringLiteral("5.0° inversion")),
                 qPrintable(event_words(ended, FootSide::kLeft)));
    }

    void what_it_cannot_word_keeps_its_message() {
        const QString message = QStringLiteral("the English message of speed_changed");
        RunEvent missing = coded(code::kSpeedChanged, {{"percent", "60"}});  // no was_percent nor time
        QCOMPARE(event_words(missing, FootSide::kRight), message);
        RunEvent garbled =
            coded(code::kSpeedChanged, {{"percent", "sixty"}, {"was_percent", "80"}, {"plan_time_s", "1"}});
        QCOMPARE(event_words(garbled, FootSide::kRight), message);
        RunEvent unknown = coded("a_code_from_a_newer_console", {});
        QCOMPARE(event_words(unknown, FootSide::kRight),
                 QStringLiteral("the English message of a_code_from_a_newer_console"));
        RunEvent bad_side = coded(code::kFootOnPlatform, {{"side", "middle"}});
        QCOMPARE(event_words(bad_side, FootSide::kRight),
                 QStringLiteral("the English message of foot_on_platform"));
        RunEvent odd_direction = coded(code::kRangeMarked, {{"direction", "sideways"}, {"angle_deg", "3"}});
        QCOMPARE(event_words(odd_direction, FootSide::kRight),
                 QStringLiteral("the English message of range_marked"));
        const RunEvent note{2.0, EventKind::kNote, "patient asked for a break"};
        QCOMPARE(event_words(note, FootSide::kRight), QStringLiteral("patient asked for a break"));
    }
};

TALUS_UI_SUITE(common, EventWordingTest);
#include "event_wording_test.moc"
