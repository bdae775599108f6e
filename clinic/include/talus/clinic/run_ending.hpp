#pragma once
// How a run ended: the facts, for whoever words them (the run screen in the clinician's language,
// talus-cli as JSON).
#include <cstdint>
#include <optional>
#include <string>

#include <QMetaType>

#include "talus/device/streaming/streamer.hpp"
#include "talus/sessions/run_event_code.hpp"
#include "talus/sessions/run_record.hpp"

namespace talus::clinic {

struct RunEnding {
    std::int64_t run_id = 0;
    sessions::RunOutcome outcome = sessions::RunOutcome::kCompleted;
    /// Why it ended when it did not complete, in the device layer's words (a fault's reason); empty when it
    /// completed.
    std::string reason;
    /// A device fault as data (device::StreamOutcome::fault): its cause and numbers, for the clinician.
    sessions::EventArgs fault;
    /// The streamer's last progress: where in the plan it ended, what was sent and answered.
    device::StreamProgress progress;
    std::int64_t samples_kept = 0;
    /// Why the log is incomplete; empty when everything was written.
    std::optional<std::string> log_problem;
    /// A jog ended (no pain after is asked for a jog).
    bool jog = false;

    /// The device did not confirm the halt that ended the run: the platform may still move.
    bool halt_unconfirmed() const {
        const auto cause = fault.find("cause");
        return cause != fault.end() && cause->second == sessions::event_code::fault_cause::kHaltUnconfirmed;
    }
};

}  // namespace talus::clinic

Q_DECLARE_METATYPE(talus::clinic::RunEnding)
