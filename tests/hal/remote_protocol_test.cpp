// The star-sensor protocol's codec: round trips of every message, and the refusals of
// truncated, padded, inconsistent, oversized and foreign messages, each named.
#include "hal/remote/sensor_payloads.h"
#include "remote_protocol_support.h"

#include <cmath>
#include <functional>

namespace starbench::hal::remote {
namespace {

std::string protocolErrorOf(const std::function<void()> &f, ErrorCode expected)
{
    try {
        f();
    } catch (const ProtocolError &e) {
        EXPECT_EQ(static_cast<int>(e.code()), static_cast<int>(expected)) << e.what();
        return e.what();
    }
    ADD_FAILURE() << "no ProtocolError";
    return {};
}

Frame sampleFrame(bool with_truth)
{
    Frame f;
    f.region = {10, 20, 3, 2};
    f.pixels = {0, 1, 65535, 300, 4096, 7};
    f.timestamp_s = 12.5;
    f.sequence = 0x1234567890ull;
    if (with_truth)
        f.truth = FrameTruth{true, 11.25, 21.75, -3.5, 1.25};
    return f;
}

TEST(SensorProtocol, headersRoundTripAndWrongOnesAreNamed)
{
    const Bytes m = encodeMessage(MessageType::CaptureWindow, 77, encodeWindow({1, 2, 3, 4}));
    ASSERT_EQ(m.size(), kHeaderBytes + 16);
    EXPECT_EQ(m[0], 'S');
    EXPECT_EQ(m[1], 'B');
    EXPECT_EQ(m[2], 'S');
    EXPECT_EQ(m[3], 'P');
    const MessageHeader h = readHeader(m);
    EXPECT_EQ(h.type, static_cast<std::uint16_t>(MessageType::CaptureWindow));
    EXPECT_EQ(h.request_id, 77u);
    EXPECT_EQ(h.payload_length, 16u);
    EXPECT_NO_THROW(checkHeader(h, kMaxRequestPayload));

    MessageHeader bad = h;
    bad.magic = 0x12345678;
    EXPECT_CONTAINS(protocolErrorOf([&] { checkHeader(bad, kMaxRequestPayload); }, ErrorCode::BadMagic),
                    "bad magic 0x12345678");
    bad = h;
    bad.version = 2;
    EXPECT_CONTAINS(protocolErrorOf([&] { checkHeader(bad, kMaxRequestPayload); }, ErrorCode::UnsupportedVersion),
                    "protocol version 2 is not supported");
    bad = h;
    bad.payload_length = kMaxRequestPayload + 1;
    EXPECT_CONTAINS(protocolErrorOf([&] { checkHeader(bad, kMaxRequestPayload); }, ErrorCode::TooLarge),
                    "CaptureWindow payload of 65 bytes exceeds the limit of 64");
    EXPECT_CONTAINS(protocolErrorOf([&] { readHeader(Bytes(5)); }, ErrorCode::Malformed), "truncated header");
}

TEST(SensorProtocol, payloadsRoundTrip)
{
    EXPECT_EQ(decodeNumber(encodeNumber(-0.125), "Number"), -0.125);
    EXPECT_TRUE(std::isnan(decodeNumber(encodeNumber(std::nan("")), "Number")));
    const PixelWindow w = decodeWindow(encodeWindow({-5, 7, 32, 24}));
    EXPECT_EQ(w.x, -5);
    EXPECT_EQ(w.y, 7);
    EXPECT_EQ(w.width, 32);
    EXPECT_EQ(w.height, 24);

    const SensorInfo info = decodeInfo(encodeInfo({2048, 1536, 20.5, 12, 4095}));
    EXPECT_EQ(info.width_px, 2048);
    EXPECT_EQ(info.height_px, 1536);
    EXPECT_EQ(info.field_of_view_deg, 20.5);
    EXPECT_EQ(info.adc_bits, 12);
    EXPECT_EQ(info.saturation_adu, 4095);

    for (bool with_truth : {false, true}) {
        const Frame in = sampleFrame(with_truth);
        double clock_s = 0.0;
        const Frame out = decodeFrame(encodeFrame(in, 99.0), clock_s);
        EXPECT_EQ(clock_s, 99.0);
        EXPECT_EQ(out.region.x, 10);
        EXPECT_EQ(out.region.height, 2);
        EXPECT_EQ(out.pixels, in.pixels);
        EXPECT_EQ(out.timestamp_s, 12.5);
        EXPECT_EQ(out.sequence, in.sequence);
        ASSERT_EQ(out.truth.has_value(), with_truth);
        if (with_truth) {
            EXPECT_TRUE(out.truth->star_visible);
            EXPECT_EQ(out.truth->star_x_px, 11.25);
            EXPECT_EQ(out.truth->star_y_px, 21.75);
            EXPECT_EQ(out.truth->table_rotation_deg, -3.5);
            EXPECT_EQ(out.truth->table_tilt_deg, 1.25);
        }
    }

    AttitudeSample a;
    a.timestamp_s = 3.0;
    a.q_w = 0.5;
    a.q_x = -0.5;
    a.q_y = 0.5;
    a.q_z = -0.5;
    a.star_count = 13;
    a.valid = true;
    double clock_s = 0.0;
    AttitudeSample b = decodeAttitude(encodeAttitude(a, 4.0), clock_s);
    EXPECT_EQ(clock_s, 4.0);
    EXPECT_EQ(b.q_x, -0.5);
    EXPECT_EQ(b.star_count, 13);
    EXPECT_TRUE(b.valid);
    EXPECT_FALSE(b.true_q_wxyz.has_value());
    a.true_q_wxyz = std::array<double, 4>{1.0, 0.0, 0.25, 0.0};
    b = decodeAttitude(encodeAttitude(a, 4.0), clock_s);
    ASSERT_TRUE(b.true_q_wxyz.has_value());
    EXPECT_EQ((*b.true_q_wxyz)[2], 0.25);

    const ErrorReply e = decodeError(encodeError({ErrorCode::DeviceFault, "star sensor: frame 3 dropped"}));
    EXPECT_EQ(e.code, ErrorCode::DeviceFault);
    EXPECT_EQ(e.text, "star sensor: frame 3 dropped");
    EXPECT_EQ(decodeError(encodeError({ErrorCode::ServerFailure, std::string(10000, 'x')})).text.size(), kMaxErrorText);
}

// A frame of an empty region carries no pixels; its codec must not copy from or into the
// null data() of an empty vector (a finding of the sensor_reply fuzz target, seen by UBSan).
TEST(SensorProtocol, anEmptyFrameRoundTrips)
{
    Frame empty;
    empty.region = {5, 6, 0, 0};
    empty.sequence = 3;
    double clock_s = 0.0;
    const Frame back = decodeFrame(encodeFrame(empty, 2.5), clock_s);
    EXPECT_EQ(back.region.x, 5);
    EXPECT_EQ(back.region.width, 0);
    EXPECT_TRUE(back.pixels.empty());
    EXPECT_EQ(back.sequence, 3u);
    EXPECT_EQ(clock_s, 2.5);
}

TEST(SensorProtocol, truncatedPaddedAndInconsistentPayloadsAreRefusedNamingTheMessage)
{
    Bytes frame = encodeFrame(sampleFrame(true), 1.0);
    double clock_s = 0.0;
    Bytes cut(frame.begin(), frame.end() - 1);
    EXPECT_CONTAINS(protocolErrorOf([&] { decodeFrame(cut, clock_s); }, ErrorCode::Malformed), "Frame payload of");
    EXPECT_CONTAINS(protocolErrorOf([&] { decodeFrame(cut, clock_s); }, ErrorCode::Malformed), "truncated");
    Bytes padded = frame;
    padded.push_back(0);
    EXPECT_CONTAINS(protocolErrorOf([&] { decodeFrame(padded, clock_s); }, ErrorCode::Malformed), "1 unexpected bytes");
    Bytes bad_flag = frame;
    bad_flag[32] = 7;  // the truth flag, after region, timestamp and sequence
    EXPECT_CONTAINS(protocolErrorOf([&] { decodeFrame(bad_flag, clock_s); }, ErrorCode::Malformed),
                    "is a flag (0 or 1), got 7");
    Frame lying = sampleFrame(false);
    lying.pixels.pop_back();
    EXPECT_CONTAINS(protocolErrorOf([&] { encodeFrame(lying, 0.0); }, ErrorCode::Malformed), "carries 5 pixels");
    Bytes wrong_count = encodeFrame(sampleFrame(false), 0.0);
    wrong_count[33] = 9;  // the pixel count's low byte
    EXPECT_CONTAINS(protocolErrorOf([&] { decodeFrame(wrong_count, clock_s); }, ErrorCode::Malformed),
                    "9 pixels for a region of 3 x 2");
    EXPECT_CONTAINS(protocolErrorOf([] { decodeNumber(Bytes(4), "SetExposure"); }, ErrorCode::Malformed),
                    "SetExposure payload of 4 bytes");
    Bytes huge_text = encodeError({ErrorCode::DeviceFault, "x"});
    huge_text[2] = 0xFF;
    huge_text[3] = 0xFF;
    EXPECT_CONTAINS(protocolErrorOf([&] { decodeError(huge_text); }, ErrorCode::Malformed), "exceeds the limit");
}

} // namespace
} // namespace starbench::hal::remote
