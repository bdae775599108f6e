#include "talus/device/drivers/await_halt.hpp"

#include <thread>

namespace talus::device {

std::optional<HaltUnconfirmed> await_halt(Driver& driver, std::optional<std::uint32_t> stop_sequence,
                                          std::chrono::milliseconds bound) {
    using Clock = HaltConfirmation::Clock;
    HaltConfirmation halt(stop_sequence, Clock::now(), bound);
    while (halt.waiting(Clock::now())) {
        const FeedbackBatch batch = driver.poll_feedback();
        for (const Feedback& feedback : batch.feedback) {
            halt.answer(feedback);
        }
        if (batch.failure) {
            halt.link_failed(*batch.failure);
        }
        if (halt.waiting(Clock::now())) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
    }
    return halt.unconfirmed(Clock::now() + std::chrono::nanoseconds(1));
}

}  // namespace talus::device
