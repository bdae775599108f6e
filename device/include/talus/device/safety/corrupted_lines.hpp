#pragma once
// How many of the device's recent lines were corrupted. A corrupted line may take an answer's place (the
// driver excuses it), which keeps one bad bit on the wire from ending a run; but a link that corrupts half
// of what it carries would then "complete" a run with half its answers never read. More than kMaxCorrupted
// of the last kWindow lines corrupted is a fault: such a link cannot be trusted with a patient.
#include <cstddef>
#include <cstdint>
#include <deque>

namespace talus::device {

class CorruptedLines {
  public:
    static constexpr std::size_t kWindow = 100;
    static constexpr std::size_t kMaxCorrupted = 10;

    /// One poll's lines: the answers read whole, and the corrupted lines.
    void add(std::int64_t whole, std::int64_t corrupted);
    bool too_many() const { return corrupted_ > kMaxCorrupted; }
    std::size_t corrupted() const { return corrupted_; }
    std::size_t lines() const { return window_.size(); }

  private:
    void push(bool corrupted);

    std::deque<bool> window_;  // the last kWindow lines, true for a corrupted one
    std::size_t corrupted_ = 0;
};

}  // namespace talus::device
