#include "talus/device/protocol/frame_codec.hpp"

#include <charconv>
#include <cstdio>
#include <vector>

#include "talus/device/protocol/crc16.hpp"

namespace talus::device::protocol {

namespace {

/// What a text field can carry: no field or frame delimiter and no control character (PROTOCOL.md).
bool allowed_in_text(char c) {
    return c != ',' && c != '*' && c != '$' && static_cast<unsigned char>(c) >= 0x20 && c != 0x7F;
}

template <class... Ts>
struct Overloaded : Ts... {
    using Ts::operator()...;
};
template <class... Ts>
Overloaded(Ts...) -> Overloaded<Ts...>;

std::string join_lengths(const Micrometres& lengths_um) {
    return std::to_string(lengths_um[0]) + "," + std::to_string(lengths_um[1]) + "," +
           std::to_string(lengths_um[2]);
}

std::string to_hex(std::uint32_t value) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%X", static_cast<unsigned>(value));
    return buffer;
}

std::string payload_of(const Frame& frame) {
    const auto seq = [](std::uint32_t sequence) { return std::to_string(sequence); };
    return std::visit(
        Overloaded{
            [&](const QueryFrame& f) { return "Q," + seq(f.sequence); },
            [&](const HomeFrame& f) { return "H," + seq(f.sequence); },
            [&](const SetpointFrame& f) {
                return "S," + seq(f.sequence) + "," + std::to_string(f.time_us) + "," +
                       join_lengths(f.lengths_um);
            },
            [&](const TimedSetpointFrame& f) {
                return "T," + seq(f.sequence) + "," + std::to_string(f.time_us) + "," +
                       join_lengths(f.lengths_um) + "," + (f.last ? "1" : "0");
            },
            [&](const CutFrame& f) { return "K," + seq(f.sequence) + "," + std::to_string(f.after_us); },
            [&](const HeartbeatFrame& f) { return "B," + seq(f.sequence); },
            [&](const EmergencyStopFrame& f) { return "E," + seq(f.sequence); },
            [&](const ResetFrame& f) { return "R," + seq(f.sequence); },
            [&](const HoldFrame& f) { return "A," + seq(f.sequence); },
            [&](const CapabilitiesFrame& f) {
                return "C," + seq(f.acknowledged) + "," + std::to_string(f.version) + "," +
                       std::to_string(f.max_rate_hz) + "," + std::to_string(f.stroke_min_um) + "," +
                       std::to_string(f.stroke_max_um) + "," + std::to_string(f.max_speed_um_s) + "," +
                       join_lengths(f.home_um) + "," + sanitize_text(f.firmware) +
                       (f.version >= kTimedQueueVersion
                            ? "," + std::to_string(f.queue_depth) + "," + std::to_string(f.control_rate_hz)
                            : std::string());
            },
            [&](const FeedbackFrame& f) {
                return "F," + seq(f.acknowledged) + "," + std::to_string(f.time_us) + "," +
                       join_lengths(f.measured_um) + "," + std::string(1, f.state) + "," + to_hex(f.faults);
            },
            [&](const ErrorFrame& f) {
                return "X," + seq(f.acknowledged) + "," + sanitize_text(f.code) + "," + sanitize_text(f.text);
            },
        },
        frame);
}

std::vector<std::string_view> split_fields(std::string_view payload) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = payload.find(',', start);
        fields.push_back(payload.substr(start, comma == std::string_view::npos ? comma : comma - start));
        if (comma == std::string_view::npos) {
            return fields;
        }
        start = comma + 1;
    }
}

/// Reads fields in order; the first one that does not parse makes the whole frame a format error.
class FieldReader {
  public:
    explicit FieldReader(std::vector<std::string_view> fields) : fields_(std::move(fields)) {}

    template <class Integer>
    Integer integer(const char* name, int base = 10) {
        const std::string_view text = next(name);
        Integer value{};
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value, base);
        if (!failed() && (text.empty() || error != std::errc() || end != text.data() + text.size())) {
            fail(std::string(name) + " is not an integer: '" + std::string(text) + "'");
        }
        return value;
    }
    /// "0" or "1", nothing else: a flag that reads as anything else means the sides disagree.
    bool flag(const char* name) {
        const std::string_view text = next(name);
        if (!failed() && text != "0" && text != "1") {
            fail(std::string(name) + " is not 0 or 1: '" + std::string(text) + "'");
        }
        return text == "1";
    }
    Micrometres lengths(const char* name) {
        return {integer<std::int64_t>(name), integer<std::int64_t>(name), integer<std::int64_t>(name)};
    }
    /// A text the encoder could not have sent is refused, not passed on: it would not survive re-encoding.
    std::string_view text(const char* name) {
        const std::string_view text = next(name);
        for (const char c : text) {
            if (!failed() && !allowed_in_text(c)) {
                char code[8];
                std::snprintf(code, sizeof code, "0x%02X",
                              static_cast<unsigned>(static_cast<unsigned char>(c)));
                fail(std::string(name) + " contains " + code + ", which a text field cannot carry");
            }
        }
        return text;
    }
    /// Call last: extra fields are an error too, since they mean the two sides disagree on the format.
    bool finish() {
        if (!failed() && index_ != fields_.size()) {
            fail("expected " + std::to_string(index_) + " fields, got " + std::to_string(fields_.size()));
        }
        return !failed();
    }
    bool failed() const { return !error_.empty(); }
    const std::string& error() const { return error_; }

  private:
    std::string_view next(const char* name) {
        if (index_ >= fields_.size()) {
            fail(std::string("missing field ") + name);
            return {};
        }
        return fields_[index_++];
    }
    void fail(std::string message) {
        if (error_.empty()) {
            error_ = std::move(message);
        }
    }

    std::vector<std::string_view> fields_;
    std::size_t index_ = 1;  // field 0 is the type
    std::string error_;
};

std::optional<Frame> read_frame(char type, FieldReader& in) {
    switch (type) {
        case 'Q':
            return QueryFrame{in.integer<std::uint32_t>("sequence")};
        case 'H':
            return HomeFrame{in.integer<std::uint32_t>("sequence")};
        case 'B':
            return HeartbeatFrame{in.integer<std::uint32_t>("sequence")};
        case 'E':
            return EmergencyStopFrame{in.integer<std::uint32_t>("sequence")};
        case 'R':
            return ResetFrame{in.integer<std::uint32_t>("sequence")};
        case 'A':
            return HoldFrame{in.integer<std::uint32_t>("sequence")};
        case 'S': {
            SetpointFrame f;
            f.sequence = in.integer<std::uint32_t>("sequence");
            f.time_us = in.integer<std::int64_t>("time_us");
            f.lengths_um = in.lengths("length_um");
            return f;
        }
        case 'T': {
            TimedSetpointFrame f;
            f.sequence = in.integer<std::uint32_t>("sequence");
            f.time_us = in.integer<std::int64_t>("time_us");
            f.lengths_um = in.lengths("length_um");
            f.last = in.flag("last");
            return f;
        }
        case 'K': {
            CutFrame f;
            f.sequence = in.integer<std::uint32_t>("sequence");
            f.after_us = in.integer<std::int64_t>("after_us");
            return f;
        }
        case 'C': {
            CapabilitiesFrame f;
            f.acknowledged = in.integer<std::uint32_t>("acknowledged");
            f.version = in.integer<int>("version");
            f.max_rate_hz = in.integer<std::int64_t>("max_rate_hz");
            f.stroke_min_um = in.integer<std::int64_t>("stroke_min_um");
            f.stroke_max_um = in.integer<std::int64_t>("stroke_max_um");
            f.max_speed_um_s = in.integer<std::int64_t>("max_speed_um_s");
            f.home_um = in.lengths("home_um");
            f.firmware = std::string(in.text("firmware"));
            if (f.version >= kTimedQueueVersion) {
                f.queue_depth = in.integer<std::int64_t>("queue_depth");
                f.control_rate_hz = in.integer<std::int64_t>("control_rate_hz");
            }
            return f;
        }
        case 'F': {
            FeedbackFrame f;
            f.acknowledged = in.integer<std::uint32_t>("acknowledged");
            f.time_us = in.integer<std::int64_t>("time_us");
            f.measured_um = in.lengths("measured_um");
            const std::string_view state = in.text("state");
            f.state = state.size() == 1 ? state[0] : '?';
            f.faults = in.integer<std::uint32_t>("faults", 16);
            return f;
        }
        case 'X': {
            ErrorFrame f;
            f.acknowledged = in.integer<std::uint32_t>("acknowledged");
            f.code = std::string(in.text("code"));
            f.text = std::string(in.text("text"));
            return f;
        }
        default:
            return std::nullopt;
    }
}

DecodeResult failure(DecodeError error, std::string message) {
    return {std::nullopt, error, std::move(message)};
}

}  // namespace

std::string sanitize_text(std::string_view text) {
    std::string clean;
    for (const char c : text) {
        if (allowed_in_text(c)) {
            clean.push_back(c);
        }
    }
    return clean;
}

std::string encode(const Frame& frame) {
    const std::string payload = payload_of(frame);
    char crc[8];
    std::snprintf(crc, sizeof crc, "%04X", static_cast<unsigned>(crc16_ccitt(payload)));
    return "$" + payload + "*" + crc + "\n";
}

DecodeResult decode(std::string_view line) {
    if (!line.empty() && line.back() == '\r') {
        line.remove_suffix(1);
    }
    if (line.size() > kMaxFrameBytes) {
        return failure(DecodeError::kFormat,
                       "frame longer than " + std::to_string(kMaxFrameBytes) + " bytes");
    }
    if (line.empty() || line.front() != '$') {
        return failure(DecodeError::kFormat, "frame does not start with '$'");
    }
    const std::size_t star = line.rfind('*');
    if (star == std::string_view::npos || line.size() - star != 5) {
        return failure(DecodeError::kFormat, "frame does not end with '*' and four hex digits");
    }
    const std::string_view payload = line.substr(1, star - 1);
    const std::string_view crc_text = line.substr(star + 1);
    std::uint16_t received_crc = 0;
    const auto [end, error] = std::from_chars(crc_text.data(), crc_text.data() + 4, received_crc, 16);
    if (error != std::errc() || end != crc_text.data() + 4) {
        return failure(DecodeError::kFormat,
                       "checksum '" + std::string(crc_text) + "' is not four hex digits");
    }
    const std::uint16_t computed_crc = crc16_ccitt(payload);
    if (computed_crc != received_crc) {
        char message[96];
        std::snprintf(message, sizeof message, "checksum mismatch: frame says %04X, contents give %04X",
                      static_cast<unsigned>(received_crc), static_cast<unsigned>(computed_crc));
        return failure(DecodeError::kChecksum, message);
    }
    std::vector<std::string_view> fields = split_fields(payload);
    if (fields[0].size() != 1) {
        return failure(DecodeError::kUnknownType,
                       "frame type '" + std::string(fields[0]) + "' is not one letter");
    }
    const char type = fields[0][0];
    FieldReader reader(std::move(fields));
    std::optional<Frame> frame = read_frame(type, reader);
    if (!frame) {
        return failure(DecodeError::kUnknownType, std::string("unknown frame type '") + type + "'");
    }
    if (!reader.finish()) {
        return failure(DecodeError::kFormat, std::string("frame ") + type + ": " + reader.error());
    }
    return {std::move(frame), DecodeError::kNone, {}};
}

}  // namespace talus::device::protocol
