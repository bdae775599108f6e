#pragma once
// The host side of the talus line protocol (device/PROTOCOL.md) over any Link: the serial driver is a
// ProtocolDriver over a SerialLink, the simulated device one over a LoopbackLink, so both run the same code.
//
// What it reads is bounded: at most Link::kMaxReadBytes a poll, lines no longer than a frame (the framer
// drops longer ones whole), and no more lines than the host's frames explain (InboundAllowance): the rest
// is dropped unread and counted, and a flood is a failure.
#include <memory>

#include "talus/device/drivers/driver.hpp"
#include "talus/device/drivers/link.hpp"
#include "talus/device/protocol/line_framer.hpp"
#include "talus/device/protocol/protocol_frames.hpp"
#include "talus/device/safety/inbound_allowance.hpp"

namespace talus::device {

struct ProtocolDriverOptions {
    int connect_timeout_ms = 2000;
    /// The newest protocol version to use with a device that speaks a newer one too: 1 keeps a version 2
    /// device to setpoints it reaches at once (for comparing the two).
    int max_protocol_version = protocol::kVersion;
    /// A corrupted frame now and then is noise; this many in a row means the link cannot be trusted.
    int max_consecutive_bad_frames = 3;
};

class ProtocolDriver : public Driver {
  public:
    ProtocolDriver(std::unique_ptr<Link> link, kinematics::Mechanism mechanism,
                   ProtocolDriverOptions options = {});
    ~ProtocolDriver() override;
    std::string name() const override { return link_->name(); }
    /// Bytes of a line begun and not yet ended: never more than protocol::kMaxFrameBytes.
    std::size_t buffered_bytes() const { return framer_.buffered_bytes(); }
    /// Lines beyond what the host's frames explain, dropped unread since connect.
    std::int64_t excess_lines() const { return allowance_.excess(); }

  protected:
    Capabilities do_connect() override;
    void do_disconnect() override;
    std::uint32_t do_home() override;
    std::uint32_t do_send_setpoint(const Setpoint& setpoint) override;
    std::uint32_t do_send_timed_setpoint(const Setpoint& setpoint, bool last) override;
    std::uint32_t do_cut_queue(double after_device_s) override;
    std::uint32_t do_heartbeat() override;
    std::uint32_t do_emergency_stop() override;
    std::uint32_t do_reset_faults() override;
    std::uint32_t do_hold_in_place() override;
    FeedbackBatch do_poll_feedback() override;

  private:
    std::uint32_t next_sequence() { return ++sequence_; }
    void send(const std::string& line);
    /// Decodes one line into batch; false when the batch has failed.
    bool take_line(const std::string& line, FeedbackBatch& batch);
    void count_bad_frame(const std::string& why, FeedbackBatch& batch);
    std::string flood_message() const;

    std::unique_ptr<Link> link_;
    ProtocolDriverOptions options_;
    LineFramer framer_;
    InboundAllowance allowance_;
    std::int64_t frames_sent_ = 0;  // since connect
    std::uint32_t sequence_ = 0;
    int consecutive_bad_frames_ = 0;
    std::size_t oversized_seen_ = 0;
};

}  // namespace talus::device
