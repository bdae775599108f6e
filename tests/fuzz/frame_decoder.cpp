// Device and host lines: decode() answers every line with either a frame or an error and a message; a frame
// it decodes is encoded to one line that decodes to the same frame. Each input is tried twice: as the line
// itself (the framing and checksum paths) and as the payload of a line with a correct checksum, since random
// bytes almost never carry a matching CRC and the field parsers behind it would go unexplored.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <type_traits>

#include "fuzz_check.hpp"
#include "talus/device/protocol/crc16.hpp"
#include "talus/device/protocol/frame_codec.hpp"

namespace {

using namespace talus::device::protocol;
using talus::fuzz::quoted;
constexpr std::string_view kHarness = "frame_decoder";

std::string lengths(const Micrometres& um) {
    return std::to_string(um[0]) + " " + std::to_string(um[1]) + " " + std::to_string(um[2]);
}

/// Every field of one frame type, texts quoted byte for byte.
struct FieldsOf {
    template <class Type>
    std::string operator()(const Type& f) const {
        if constexpr (std::is_same_v<Type, SetpointFrame>) {
            return "S seq " + std::to_string(f.sequence) + " t " + std::to_string(f.time_us) + " um " +
                   lengths(f.lengths_um);
        } else if constexpr (std::is_same_v<Type, TimedSetpointFrame>) {
            return "T seq " + std::to_string(f.sequence) + " t " + std::to_string(f.time_us) + " um " +
                   lengths(f.lengths_um) + " last " + std::to_string(f.last);
        } else if constexpr (std::is_same_v<Type, CutFrame>) {
            return "K seq " + std::to_string(f.sequence) + " after " + std::to_string(f.after_us);
        } else if constexpr (std::is_same_v<Type, CapabilitiesFrame>) {
            return "C ack " + std::to_string(f.acknowledged) + " v " + std::to_string(f.version) + " rate " +
                   std::to_string(f.max_rate_hz) + " stroke " + std::to_string(f.stroke_min_um) + " " +
                   std::to_string(f.stroke_max_um) + " speed " + std::to_string(f.max_speed_um_s) + " home " +
                   lengths(f.home_um) + " firmware " + quoted(f.firmware) + " queue " +
                   std::to_string(f.queue_depth) + " control " + std::to_string(f.control_rate_hz);
        } else if constexpr (std::is_same_v<Type, FeedbackFrame>) {
            return "F ack " + std::to_string(f.acknowledged) + " t " + std::to_string(f.time_us) + " um " +
                   lengths(f.measured_um) + " state " + quoted(std::string_view(&f.state, 1)) + " faults " +
                   std::to_string(f.faults);
        } else if constexpr (std::is_same_v<Type, ErrorFrame>) {
            return "X ack " + std::to_string(f.acknowledged) + " code " + quoted(f.code) + " text " +
                   quoted(f.text);
        } else {
            // Q, H, B, E and R carry a sequence number only; the variant index tells them apart.
            return "seq " + std::to_string(f.sequence);
        }
    }
};

/// Two frames are equal when their descriptions are.
std::string describe(const Frame& frame) {
    return std::visit(FieldsOf{}, frame) + " (type index " + std::to_string(frame.index()) + ")";
}

void check_round_trip(std::string_view line) {
    const DecodeResult decoded = decode(line);
    if (!decoded.frame) {
        talus::fuzz::require(decoded.error != DecodeError::kNone && !decoded.message.empty(), kHarness,
                             [&] { return "no frame and no error for " + quoted(line); });
        return;
    }
    talus::fuzz::require(decoded.error == DecodeError::kNone, kHarness,
                         [&] { return "a frame and an error for " + quoted(line) + ": " + decoded.message; });
    const std::string encoded = encode(*decoded.frame);
    talus::fuzz::require(
        !encoded.empty() && encoded.back() == '\n' && encoded.find('\n') == encoded.size() - 1, kHarness,
        [&] { return "encode wrote " + quoted(encoded) + ", not one line, for " + quoted(line); });
    const DecodeResult again = decode(std::string_view(encoded).substr(0, encoded.size() - 1));
    talus::fuzz::require(again.frame.has_value(), kHarness, [&] {
        return quoted(line) + " decodes, but its encoding " + quoted(encoded) + " does not: " + again.message;
    });
    talus::fuzz::require(describe(*decoded.frame) == describe(*again.frame), kHarness, [&] {
        return quoted(line) + " decodes to " + describe(*decoded.frame) + " but its encoding " +
               quoted(encoded) + " to " + describe(*again.frame);
    });
}

std::string with_valid_checksum(std::string_view payload) {
    char crc[8];
    std::snprintf(crc, sizeof crc, "%04X", static_cast<unsigned>(talus::device::crc16_ccitt(payload)));
    return "$" + std::string(payload) + "*" + crc;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // decode() is given what the line framer cuts: never a "\n" inside.
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    const std::string_view line = bytes.substr(0, bytes.find('\n'));
    check_round_trip(line);
    check_round_trip(with_valid_checksum(line));
    return 0;
}
