#pragma once
#include <optional>
#include <string>
#include <vector>

#include "talus/device/feedback.hpp"

namespace talus::device {

/// Everything one poll of the device brought: the feedback that arrived intact, in order, and, when the link
/// or the device failed, why. Feedback that arrived before a failure is kept, so it can still be logged.
struct FeedbackBatch {
    std::vector<Feedback> feedback;
    std::vector<std::string> warnings;  // a corrupted frame, tolerated because the next ones were intact
    std::optional<std::string> failure;
};

}  // namespace talus::device
