#include "talus/device/safety/pending_answers.hpp"

#include <algorithm>

#include "talus/device/protocol/sequence_numbers.hpp"

namespace talus::device {

void PendingAnswers::clear() {
    pending_.clear();
    setpoints_pending_ = 0;
    last_sent_.reset();
    excuses_ = 0;
    stale_ = 0;
    excused_ = 0;
    overflowed_ = 0;
}

void PendingAnswers::sent(const SentFrame& frame) {
    if (pending_.size() >= kMaxPending) {
        pop_front();
        ++overflowed_;
    }
    pending_.push_back(frame);
    setpoints_pending_ += is_setpoint(frame.kind);
    last_sent_ = frame.sequence;
}

void PendingAnswers::corrupted_lines(std::size_t count) {
    excuses_ = std::min(max_excuses_, excuses_ + count);
}

void PendingAnswers::pop_front() {
    setpoints_pending_ -= is_setpoint(pending_.front().kind);
    pending_.pop_front();
}

PendingAnswers::Taken PendingAnswers::take(std::uint32_t acknowledged) {
    Taken taken;
    if (last_sent_ && sequence_after(acknowledged, *last_sent_)) {
        taken.verdict = Verdict::kAhead;
        taken.problem = "the device acknowledged frame " + std::to_string(acknowledged) +
                        ", which the host never sent (the last frame sent is " + std::to_string(*last_sent_) +
                        ")";
        return taken;
    }
    // Sequences are consecutive, so the answer is usually found at once; a search covers the rest.
    std::size_t index = pending_.size();
    if (!pending_.empty()) {
        const std::uint32_t offset = acknowledged - pending_.front().sequence;
        if (offset < pending_.size() && pending_[offset].sequence == acknowledged) {
            index = offset;
        } else {
            const auto found = std::find_if(pending_.begin(), pending_.end(), [&](const SentFrame& frame) {
                return frame.sequence == acknowledged;
            });
            index = static_cast<std::size_t>(found - pending_.begin());
        }
    }
    if (index == pending_.size()) {
        ++stale_;
        return taken;  // kStale
    }
    taken.frame = pending_[index];
    if (index > excuses_) {
        taken.verdict = Verdict::kSkipped;
        taken.problem = "the device answered " + describe_frame(taken.frame) + " but not the " +
                        std::to_string(index) + " frame(s) sent before it, the first of them " +
                        describe_frame(pending_.front()) +
                        " (the device answers every frame, in order, and no corrupted line took their place)";
        return taken;
    }
    excuses_ -= index;
    excused_ += static_cast<std::int64_t>(index);
    for (std::size_t i = 0; i <= index; ++i) {
        pop_front();
    }
    taken.verdict = Verdict::kAnswer;
    return taken;
}

}  // namespace talus::device
