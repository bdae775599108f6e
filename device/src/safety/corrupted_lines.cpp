#include "talus/device/safety/corrupted_lines.hpp"

#include <algorithm>

namespace talus::device {

void CorruptedLines::add(std::int64_t whole, std::int64_t corrupted) {
    // Interleaved, as they most likely came; only the count in the window matters. A poll with more lines
    // than the window keeps its last kWindow.
    whole = std::min<std::int64_t>(whole, kWindow);
    corrupted = std::min<std::int64_t>(corrupted, kWindow);
    while (whole > 0 || corrupted > 0) {
        if (corrupted > 0) {
            push(true);
            --corrupted;
        }
        if (whole > 0) {
            push(false);
            --whole;
        }
    }
}

void CorruptedLines::push(bool corrupted) {
    window_.push_back(corrupted);
    corrupted_ += corrupted ? 1 : 0;
    if (window_.size() > kWindow) {
        corrupted_ -= window_.front() ? 1 : 0;
        window_.pop_front();
    }
}

}  // namespace talus::device
