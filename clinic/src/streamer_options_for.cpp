#include "talus/clinic/streamer_options_for.hpp"

namespace talus::clinic {

device::StreamerOptions streamer_options_for(const sessions::SessionPlan& plan, double time_scale) {
    device::StreamerOptions options;
    options.time_scale = time_scale;
    options.glide_angular_speed_deg_s = plan.transition_speed_deg_s;
    return options;
}

}  // namespace talus::clinic
