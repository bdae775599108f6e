#include "talus/device/protocol/frame_codec.hpp"

#include <gtest/gtest.h>

#include "talus/device/protocol/crc16.hpp"
#include "talus/device/protocol/line_framer.hpp"
#include "talus/device/protocol/micrometres.hpp"

namespace talus::device {
namespace {

using namespace protocol;

TEST(Crc16, MatchesTheCcittFalseCheckValue) {
    EXPECT_EQ(crc16_ccitt("123456789"), 0x29B1);
}

TEST(FrameCodec, SetpointRoundTripsAndLooksAsDocumented) {
    const SetpointFrame frame{42, 1230000, {215000, 215001, 214999}};
    const std::string line = encode(frame);
    EXPECT_EQ(line.substr(0, 34), "$S,42,1230000,215000,215001,214999");
    ASSERT_EQ(line.back(), '\n');
    const DecodeResult decoded = decode(std::string_view(line).substr(0, line.size() - 1));
    ASSERT_TRUE(decoded.frame) << decoded.message;
    const auto* back = std::get_if<SetpointFrame>(&*decoded.frame);
    ASSERT_NE(back, nullptr);
    EXPECT_EQ(back->sequence, 42u);
    EXPECT_EQ(back->time_us, 1230000);
    EXPECT_EQ(back->lengths_um, frame.lengths_um);
}

TEST(FrameCodec, EveryFrameTypeRoundTrips) {
    const std::vector<Frame> frames{
        QueryFrame{1},
        HomeFrame{2},
        HeartbeatFrame{3},
        EmergencyStopFrame{4},
        ResetFrame{4294967295u},
        CapabilitiesFrame{1, 1, 500, 165000, 265000, 50000, {215000, 215000, 215000}, "sim 1"},
        CapabilitiesFrame{
            1, kVersion, 500, 165000, 265000, 50000, {215000, 215000, 215000}, "sim 2", 256, 1000},
        TimedSetpointFrame{9, 1230000, {215000, 215001, 214999}, false},
        TimedSetpointFrame{10, 1235000, {215000, 215001, 214999}, true},
        CutFrame{11, 1232000},
        HoldFrame{12},
        FeedbackFrame{7, 99, {1, -2, 3}, 'M', 0x8000001F},
        ErrorFrame{8, "LIMIT", "leg 1 too long"},
    };
    for (const Frame& frame : frames) {
        std::string line = encode(frame);
        line.pop_back();
        const DecodeResult decoded = decode(line);
        ASSERT_TRUE(decoded.frame) << line << ": " << decoded.message;
        EXPECT_EQ(decoded.frame->index(), frame.index()) << line;
        EXPECT_EQ(encode(*decoded.frame), encode(frame));
    }
}

TEST(FrameCodec, VersionTwoAddsTheQueueToTheCapabilitiesAndTwoTimedFrames) {
    EXPECT_EQ(encode(TimedSetpointFrame{9, 1230000, {215000, 215001, 214999}, true}).substr(0, 35),
              "$T,9,1230000,215000,215001,214999,1");
    EXPECT_EQ(encode(CutFrame{11, 1232000}).substr(0, 13), "$K,11,1232000");
    // A version 1 frame has no queue fields, a version 2 frame must have both.
    const std::string v1 = encode(CapabilitiesFrame{1, 1, 500, 1, 2, 3, {4, 5, 6}, "old", 256, 1000});
    EXPECT_EQ(v1.find("256"), std::string::npos) << v1;
    const std::string v2 = encode(CapabilitiesFrame{1, 2, 500, 1, 2, 3, {4, 5, 6}, "new", 256, 1000});
    EXPECT_NE(v2.find(",new,256,1000*"), std::string::npos) << v2;
    std::string line = v2;
    line.pop_back();
    const auto decoded = std::get<CapabilitiesFrame>(*decode(line).frame);
    EXPECT_EQ(decoded.queue_depth, 256);
    EXPECT_EQ(decoded.control_rate_hz, 1000);
}

TEST(FrameCodec, AFlippedBitIsAChecksumError) {
    std::string line = encode(FeedbackFrame{7, 99, {215000, 215000, 215000}, 'M', 0});
    line.pop_back();
    line[10] = static_cast<char>(line[10] ^ 0x01);
    const DecodeResult decoded = decode(line);
    EXPECT_FALSE(decoded.frame);
    EXPECT_EQ(decoded.error, DecodeError::kChecksum);
    EXPECT_NE(decoded.message.find("checksum mismatch"), std::string::npos);
}

/// A frame with a correct checksum over wrong contents.
std::string framed(const std::string& payload) {
    char crc[8];
    std::snprintf(crc, sizeof crc, "%04X", static_cast<unsigned>(crc16_ccitt(payload)));
    return "$" + payload + "*" + crc;
}

TEST(FrameCodec, WrongFieldsAreFormatErrorsNamingTheField) {
    const DecodeResult no_queue = decode(framed("C,1,2,500,1,2,3,4,5,6,new"));
    EXPECT_EQ(no_queue.error, DecodeError::kFormat);
    EXPECT_NE(no_queue.message.find("queue_depth"), std::string::npos) << no_queue.message;
    const DecodeResult bad_flag = decode(framed("T,9,1230000,215000,215001,214999,2"));
    EXPECT_EQ(bad_flag.error, DecodeError::kFormat);
    EXPECT_NE(bad_flag.message.find("last is not 0 or 1"), std::string::npos) << bad_flag.message;
    EXPECT_EQ(decode(framed("K,11")).error, DecodeError::kFormat);

    DecodeResult missing = decode(framed("S,1,100,1,2"));
    EXPECT_EQ(missing.error, DecodeError::kFormat);
    EXPECT_NE(missing.message.find("missing field length_um"), std::string::npos) << missing.message;

    DecodeResult extra = decode(framed("B,1,2"));
    EXPECT_EQ(extra.error, DecodeError::kFormat);

    DecodeResult not_number = decode(framed("S,1,1.5,1,2,3"));
    EXPECT_EQ(not_number.error, DecodeError::kFormat);
    EXPECT_NE(not_number.message.find("time_us"), std::string::npos) << not_number.message;

    DecodeResult negative_sequence = decode(framed("B,-1"));
    EXPECT_EQ(negative_sequence.error, DecodeError::kFormat);

    EXPECT_EQ(decode(framed("Z,1")).error, DecodeError::kUnknownType);
    EXPECT_EQ(decode("S,1,2*0000").error, DecodeError::kFormat);
    EXPECT_EQ(decode("$S,1,2").error, DecodeError::kFormat);
    EXPECT_EQ(decode("").error, DecodeError::kFormat);
}

TEST(FrameCodec, TextFieldsCannotBreakTheFraming) {
    std::string line = encode(ErrorFrame{1, "X", "a,b*c$d\x01"});
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 3);
    line.pop_back();
    const DecodeResult decoded = decode(line);
    ASSERT_TRUE(decoded.frame) << decoded.message;
    EXPECT_EQ(std::get<ErrorFrame>(*decoded.frame).text, "abcd");
}

TEST(FrameCodec, CarriageReturnIsTolerated) {
    std::string line = encode(HeartbeatFrame{5});
    line.back() = '\r';
    EXPECT_TRUE(decode(line).frame);
}

TEST(LineFramer, SplitsAcrossChunksAndDropsOversizedLines) {
    LineFramer framer(16);
    EXPECT_TRUE(framer.feed("$B,1*").empty());
    auto lines = framer.feed("ABCD\n$B,2");
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(lines[0], "$B,1*ABCD");
    lines = framer.feed(std::string(40, 'x') + "\nok\n");
    ASSERT_EQ(lines.size(), 1u);  // "$B,2" + 40 x is one oversized line, dropped whole
    EXPECT_EQ(lines[0], "ok");
    EXPECT_EQ(framer.oversized_lines(), 1u);
}

TEST(Micrometres, RoundToNearest) {
    EXPECT_EQ(to_micrometres(0.2150004), 215000);
    EXPECT_EQ(to_micrometres(0.2150006), 215001);
    EXPECT_EQ(to_micrometres(-0.0000006), -1);
    EXPECT_DOUBLE_EQ(from_micrometres(215000), 0.215);
}

TEST(FrameCodec, VersionThreeAddsTheHoldFrame) {
    EXPECT_EQ(encode(HoldFrame{77}).substr(0, 6), "$A,77*");
    const DecodeResult decoded = decode(framed("A,77"));
    ASSERT_TRUE(decoded.frame) << decoded.message;
    EXPECT_EQ(std::get<HoldFrame>(*decoded.frame).sequence, 77u);
    EXPECT_EQ(decode(framed("A,77,1")).error, DecodeError::kFormat);  // one field only
}

}  // namespace
}  // namespace talus::device
