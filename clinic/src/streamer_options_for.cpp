#include "talus/clinic/streamer_options_for.hpp"

#include <algorithm>

namespace talus::clinic {

device::StreamerOptions streamer_options_for(const sessions::SessionPlan& plan, double time_scale) {
    device::StreamerOptions options;
    options.time_scale = time_scale;
    options.glide_angular_speed_deg_s = plan.transition_speed_deg_s;
    // The queue's lead is counted in session seconds, but what it rides out is a host stall, which lasts
    // wall seconds: a clock run faster (tests, the demo) needs as many more session seconds ahead, or a
    // 20 ms stall at time scale 10 empties a 100 ms queue. The device's queue depth still bounds it.
    options.queue_lead_s = device::StreamerOptions{}.queue_lead_s * std::max(1.0, time_scale);
    return options;
}

}  // namespace talus::clinic
