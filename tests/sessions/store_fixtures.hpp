#pragma once
// A store with one patient and one begun run, and logged samples built from a real trajectory.
#include <vector>

#include "talus/sessions/logged_sample.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::testing {

struct StoreWithRun {
    sessions::SessionStore store;
    sessions::Patient patient;
    sessions::RunRecord run;
};

StoreWithRun store_with_run(const std::filesystem::path& file);
/// count samples of a short dorsiflexion trajectory, every other one with measured lengths and a device
/// report (and angles when with_measured_angles).
std::vector<sessions::LoggedSample> logged_samples(std::size_t count, bool with_measured_angles = false);

}  // namespace talus::testing
