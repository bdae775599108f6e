#pragma once
// What of a recovery file its run in the database holds already. A process killed between the commit of
// a batch and the cut of the file's copy of it leaves a file whose rows, or some of them, are in the
// database; imported again as they are, their samples would collide with themselves and the whole file
// be refused. Rows that are there, as they are in the file, are passed over; a sample that is there but
// was commanded otherwise means the file is not this run's record, and nothing is imported.
#include <cstdint>
#include <optional>
#include <string>

#include "talus/sessions/run_recovery_contents.hpp"

namespace talus::sessions {

class SessionStore;

struct RecoveryOverlap {
    /// The rows to add: samples not in the run, measurements it does not hold as the file says, events it
    /// has not (as many times as the file has them).
    RunRecoveryContents lacking;
    std::int64_t samples_there = 0;
    std::int64_t measurements_there = 0;
    std::int64_t events_there = 0;
    /// Why the file and the run disagree ("sample 12 is in the run with another commanded pose"), or the
    /// file with itself (a sample in it twice), if they do.
    std::optional<std::string> conflict;
    /// The first sample whose measured values the import would write over (it holds others already): on
    /// a closed run that is a change of what was recorded, and the file is refused.
    std::optional<std::int64_t> first_overwritten;
};

RecoveryOverlap overlap_with_run(const SessionStore& store, const RunRecoveryContents& contents);

}  // namespace talus::sessions
