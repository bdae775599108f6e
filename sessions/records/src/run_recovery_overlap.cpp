#include "run_recovery_overlap.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

/// Bit for bit, as the database gives back what it was given.
bool same_commanded(const TrajectorySample& a, const TrajectorySample& b) {
    return a.t_s == b.t_s && a.angles_rad == b.angles_rad &&
           a.angular_velocity_rad_s == b.angular_velocity_rad_s && a.lengths_m == b.lengths_m &&
           a.leg_speeds_m_s == b.leg_speeds_m_s && a.exercise_index == b.exercise_index &&
           a.repetition == b.repetition && a.phase == b.phase;
}

/// The stored sample holds what the measurement would write (its angles and report only when it has
/// them: the database keeps what an earlier answer said for what a later one leaves out).
bool holds(const LoggedSample& stored, const Measurement& measurement) {
    return stored.measured_lengths_m && *stored.measured_lengths_m == measurement.lengths_m &&
           (!measurement.angles_rad || stored.measured_angles_rad == measurement.angles_rad) &&
           (!measurement.device || stored.device == measurement.device);
}

/// A file sample's own measured fields, as the measurement that would write them.
std::optional<Measurement> measurement_in(const LoggedSample& sample) {
    if (!sample.measured_lengths_m) {
        return std::nullopt;
    }
    return Measurement{sample.sequence, *sample.measured_lengths_m, sample.measured_angles_rad,
                       sample.device};
}

}  // namespace

RecoveryOverlap overlap_with_run(const SessionStore& store, const RunRecoveryContents& contents) {
    const std::int64_t run_id = contents.header.run_id;
    std::map<std::int64_t, LoggedSample> stored;
    for (LoggedSample& sample : store.samples(run_id)) {
        stored.emplace(sample.sequence, std::move(sample));
    }
    RecoveryOverlap overlap;
    overlap.lacking.header = contents.header;
    overlap.lacking.outcome = contents.outcome;
    overlap.lacking.ended_at = contents.ended_at;
    std::vector<Measurement> carried;  // the measured fields of samples that are there already
    std::set<std::int64_t> in_the_file;
    for (const LoggedSample& sample : contents.samples) {
        if (!in_the_file.insert(sample.sequence).second) {
            // No run logs a sequence twice: the file was damaged or put together by hand.
            overlap.conflict = "sample " + std::to_string(sample.sequence) +
                               " is in the file twice (no run logs a sample twice)";
            return overlap;
        }
        const auto there = stored.find(sample.sequence);
        if (there == stored.end()) {
            overlap.lacking.samples.push_back(sample);
            continue;
        }
        if (!same_commanded(there->second.commanded, sample.commanded)) {
            overlap.conflict = "sample " + std::to_string(sample.sequence) +
                               " is in the run already with another commanded pose or time (is this file "
                               "this run's?)";
            return overlap;
        }
        ++overlap.samples_there;
        if (const std::optional<Measurement> measured = measurement_in(sample);
            measured && !holds(there->second, *measured)) {
            carried.push_back(*measured);
        }
    }
    // Carried first: a later measurement of the same sample in the file writes over them, as it did.
    overlap.lacking.measurements = carried;
    for (const Measurement& measurement : contents.measurements) {
        const auto there = stored.find(measurement.sequence);
        if (there != stored.end() && holds(there->second, measurement)) {
            ++overlap.measurements_there;
        } else {
            overlap.lacking.measurements.push_back(measurement);
        }
    }
    for (const Measurement& measurement : overlap.lacking.measurements) {
        const auto there = stored.find(measurement.sequence);
        if (there != stored.end() && there->second.measured_lengths_m) {
            overlap.first_overwritten = measurement.sequence;
            break;
        }
    }
    std::vector<RunEvent> unmatched;
    for (const StoredEvent& event : store.events(run_id)) {
        unmatched.push_back(event.event);
    }
    for (const RunEvent& event : contents.events) {
        const auto there = std::find(unmatched.begin(), unmatched.end(), event);
        if (there == unmatched.end()) {
            overlap.lacking.events.push_back(event);
        } else {
            unmatched.erase(there);  // each stored event answers for one in the file
            ++overlap.events_there;
        }
    }
    return overlap;
}

}  // namespace talus::sessions
