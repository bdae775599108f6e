#pragma once
// How many lines the device may send. It answers each host frame with one frame, so what it sends is
// explained by what the host sent: every host frame earns the device kLinesPerHostFrame lines, its answer
// (owed until it comes, however many frames the host sent at once: a burst of timed setpoints, protocol
// version 2) and one more, banked up to kBurstLines (leftovers of an earlier session, line noise). A line
// beyond the allowance is dropped unread and counted; more than kFloodLines of them in a session is a
// flood, and the link cannot be trusted.
//
// An honest device sends one line per host frame, so it keeps the allowance full and never comes near the
// bound, however late the host reads; a device that sends three lines per frame is a flood after about
// (kBurstLines + kFloodLines) frames, one that floods hundreds of lines a millisecond within one read.
#include <algorithm>
#include <cstdint>

namespace talus::device {

class InboundAllowance {
  public:
    static constexpr std::int64_t kLinesPerHostFrame = 2;
    static constexpr std::int64_t kBurstLines = 64;
    static constexpr std::int64_t kFloodLines = 64;

    void reset() {
        answers_owed_ = 0;
        lines_banked_ = kBurstLines;
        excess_ = 0;
    }
    void host_frame_sent() {
        ++answers_owed_;
        lines_banked_ = std::min(kBurstLines, lines_banked_ + kLinesPerHostFrame - 1);
    }
    /// One line arrived: true when the allowance covers it (read it), false when it is excess (drop it).
    bool take_line() {
        if (answers_owed_ > 0) {
            --answers_owed_;
            return true;
        }
        if (lines_banked_ > 0) {
            --lines_banked_;
            return true;
        }
        ++excess_;
        return false;
    }
    /// Lines dropped for being beyond the allowance since reset().
    std::int64_t excess() const { return excess_; }
    bool flooded() const { return excess_ > kFloodLines; }

  private:
    std::int64_t answers_owed_ = 0;
    std::int64_t lines_banked_ = kBurstLines;
    std::int64_t excess_ = 0;
};

}  // namespace talus::device
