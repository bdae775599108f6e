#pragma once
// What of a run's log waits for the database at this moment: rows pushed and not yet committed, and why the
// database refuses them when it does (a server gone, a full disk). The streamer stops such a run safely;
// until it is closed the rows stay in memory and arrive if the database takes them again, and what it
// still refuses then goes to the run's recovery file (sessions/sample_writer.hpp).
#include <cstdint>
#include <optional>
#include <string>

namespace talus::clinic {

struct LogBacklog {
    /// Rows (samples, measurements, events) not yet in the database.
    std::int64_t rows_waiting = 0;
    /// The database's refusal, in the store's words; none while it takes the log.
    std::optional<std::string> problem;
    /// Worth telling the clinician: the database refuses, or more than about a second of a fast run waits
    /// (a few rows always wait between two commits, 50 ms apart).
    bool worth_showing() const { return problem.has_value() || rows_waiting >= 1000; }
};

}  // namespace talus::clinic
