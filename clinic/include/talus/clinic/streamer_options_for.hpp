#pragma once
// How a plan is streamed: the one place where a run's device::StreamerOptions are made, for the console and
// talus-cli alike, so that what the clinician chose in the plan (its transition speed) is what the
// streamer's own glides (the lead-in, the stop back to neutral) move at.
#include "talus/device/streaming/streamer.hpp"
#include "talus/sessions/session_plan.hpp"

namespace talus::clinic {

/// The options for streaming `plan`: glides at the plan's transition speed, the clock `time_scale` times
/// faster than the wall's (1 for a patient), and a version 2 queue as many wall seconds ahead as at time
/// scale 1. Everything else is the streamer's default.
device::StreamerOptions streamer_options_for(const sessions::SessionPlan& plan, double time_scale);

}  // namespace talus::clinic
