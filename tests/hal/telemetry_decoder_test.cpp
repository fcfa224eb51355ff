// The streaming decoder: frames in any pieces, bad frames counted and skipped, the next
// sync word found again, nothing half-read; and the time tags carried onto the bench clock.
#include "hal/telemetry/frame_decoder.h"
#include "hal/telemetry/frame_encoder.h"
#include "hal/telemetry/tag_clock.h"
#include "telemetry_fixture.h"

#include <gtest/gtest.h>
#include <random>

namespace starbench::hal::telemetry {
namespace {

using testing_support::peerDescription;
using testing_support::simdContent;
using testing_support::simdDescription;
using Bytes = std::vector<std::uint8_t>;

struct Seen {
    std::vector<double> ticks_s;
    std::vector<std::array<double, 4>> q;
    std::vector<std::vector<DecodedStar>> stars;
    std::vector<bool> valid;
};

Seen decodeAll(FrameDecoder &decoder, const Bytes &stream, std::size_t piece = 0, unsigned seed = 1)
{
    Seen seen;
    auto sink = [&](const DecodedFrame &f) {
        seen.ticks_s.push_back(f.tag_s);
        seen.q.push_back(f.q_wxyz);
        seen.stars.push_back(f.stars);
        seen.valid.push_back(f.valid);
    };
    std::mt19937 random(seed);
    for (std::size_t i = 0; i < stream.size();) {
        const std::size_t n = piece ? piece : 1 + random() % 97;
        const std::size_t take = std::min(n, stream.size() - i);
        decoder.feed(stream.data() + i, take, sink);
        i += take;
    }
    return seen;
}

void append(Bytes &to, const Bytes &from) { to.insert(to.end(), from.begin(), from.end()); }

TEST(TelemetryDecoder, everyFrameDecodesWhateverPiecesTheBytesArriveIn)
{
    const FrameDescription d = simdDescription();
    Bytes stream;
    for (int k = 0; k < 50; ++k)
        append(stream, encodeFrame(d, simdContent(k, k % 5)));
    for (std::size_t piece : {std::size_t(1), std::size_t(7), std::size_t(64), std::size_t(0), stream.size()}) {
        FrameDecoder decoder(d);
        const Seen seen = decodeAll(decoder, stream, piece);
        ASSERT_EQ(seen.q.size(), 50u) << "piece " << piece;
        EXPECT_EQ(decoder.counters().frames_bad, 0u);
        EXPECT_EQ(decoder.counters().bytes_skipped, 0u);
        for (int k = 0; k < 50; ++k) {
            const auto want = simdContent(k, k % 5);
            EXPECT_NEAR(seen.ticks_s[k], 0.2 * k, 1e-9);
            for (int i = 0; i < 4; ++i)
                EXPECT_NEAR(seen.q[k][i], want.q_wxyz[i], 2e-9);
            ASSERT_EQ(seen.stars[k].size(), static_cast<std::size_t>(k % 5));
            for (std::size_t s = 0; s < seen.stars[k].size(); ++s) {
                EXPECT_NEAR(seen.stars[k][s].x_px, want.stars[s].at("x_px"), 2e-5);
                EXPECT_NEAR(seen.stars[k][s].y_px, want.stars[s].at("y_px"), 2e-5);
            }
            EXPECT_TRUE(seen.valid[k]);
        }
    }
}

TEST(TelemetryDecoder, badFramesAreCountedSkippedAndTheNextSyncIsFound)
{
    const FrameDescription d = simdDescription();
    Bytes stream;
    append(stream, {0x00, 0xEB, 0x13, 0x90, 0xEB});  // garbage with a partial sync
    append(stream, encodeFrame(d, simdContent(0)));
    Bytes flipped = encodeFrame(d, simdContent(1));
    flipped[17] ^= 0x08;  // one bit in the quaternion
    append(stream, flipped);
    append(stream, encodeFrame(d, simdContent(2)));
    Bytes cut = encodeFrame(d, simdContent(3));
    cut.resize(30);  // cut short: the next frame's start is read as its rest
    append(stream, cut);
    append(stream, encodeFrame(d, simdContent(4)));
    append(stream, {0xEB, 0x90, 0x01, 0x02});  // a false sync in garbage
    append(stream, Bytes(40, 0x55));
    append(stream, encodeFrame(d, simdContent(5)));
    Bytes bad_crc = encodeFrame(d, simdContent(6));
    bad_crc[63] ^= 0xFF;
    append(stream, bad_crc);
    append(stream, encodeFrame(d, simdContent(7)));
    for (std::size_t piece : {std::size_t(1), std::size_t(0), stream.size()}) {
        FrameDecoder decoder(d);
        const Seen seen = decodeAll(decoder, stream, piece, 7);
        ASSERT_EQ(seen.ticks_s.size(), 5u) << "piece " << piece;  // frames 0, 2, 4, 5, 7
        const double want[] = {0.0, 0.4, 0.8, 1.0, 1.4};
        for (std::size_t i = 0; i < 5; ++i)
            EXPECT_NEAR(seen.ticks_s[i], want[i], 1e-9) << i;
        EXPECT_EQ(decoder.counters().frames_good, 5u);
        EXPECT_EQ(decoder.counters().bad_check, 4u);  // flipped, cut, false sync, bad CRC
        EXPECT_EQ(decoder.counters().frames_bad, 4u);
        EXPECT_GE(decoder.counters().bytes_skipped, 5u + 30u + 44u + 64u);
    }
}

TEST(TelemetryDecoder, aStarCountBeyondTheBlockIsABadFrameNotAHalfReadOne)
{
    const FrameDescription d = simdDescription();
    Bytes frame = encodeFrame(d, simdContent(0, 2));
    frame[25] = 9;  // stars_sent beyond max 4, the check recomputed so only the layout is wrong
    const Checker crc(d.check->spec);
    const std::uint32_t c = crc.compute(frame.data() + 2, 60);
    frame[62] = static_cast<std::uint8_t>(c >> 8);
    frame[63] = static_cast<std::uint8_t>(c & 0xFF);
    FrameDecoder decoder(d);
    const Seen seen = decodeAll(decoder, frame, 0);
    EXPECT_TRUE(seen.q.empty());
    EXPECT_EQ(decoder.counters().bad_layout, 1u);
}

TEST(TelemetryDecoder, anInvalidModeGivesAnInvalidSampleAndANonUnitQuaternionABadFrame)
{
    const FrameDescription d = simdDescription();
    FrameContent standby = simdContent(0);
    standby.values["mode"] = 0;
    FrameContent stretched = simdContent(1);
    for (double &q : stretched.q_wxyz)
        q *= 1.5;
    Bytes stream = encodeFrame(d, standby);
    append(stream, encodeFrame(d, stretched));
    FrameDecoder decoder(d);
    const Seen seen = decodeAll(decoder, stream, 0);
    ASSERT_EQ(seen.valid.size(), 1u);
    EXPECT_FALSE(seen.valid[0]);
    EXPECT_EQ(decoder.counters().bad_value, 1u);
}

Bytes peerFrame(const FrameDescription &d, int k, int stars)
{
    FrameContent c;
    c.q_wxyz = testing_support::axisAngle(1, 2, 3, 0.1 * k);
    c.values = {{"message_id", 0x21}, {"valid_flag", 1}, {"stars_used", stars}, {"seconds", 1000 + k},
                {"subseconds", 0x7D7E}, {"sequence", k}};
    for (int s = 0; s < stars; ++s)
        c.stars.push_back({{"x_px", 126.0 + s}, {"y_px", 512.0 - 3.2 * s}, {"magnitude", 4.5}});
    return encodeFrame(d, c);
}

TEST(TelemetryDecoder, aLengthFieldEscapedFormatDecodesAndATruncatedFrameIsCaughtAtTheNextSync)
{
    const FrameDescription d = peerDescription();
    Bytes stream;
    for (int k = 0; k < 4; ++k)
        append(stream, peerFrame(d, k, k + 1));
    Bytes cut = peerFrame(d, 4, 2);
    cut.resize(cut.size() / 2);
    append(stream, cut);
    append(stream, peerFrame(d, 5, 6));
    Bytes long_length = peerFrame(d, 6, 1);
    long_length[1] = 200;  // beyond the longest frame
    append(stream, long_length);
    append(stream, peerFrame(d, 7, 0));
    FrameDecoder decoder(d);
    const Seen seen = decodeAll(decoder, stream, 1);
    ASSERT_EQ(seen.ticks_s.size(), 6u);
    const int want[] = {0, 1, 2, 3, 5, 7};
    for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(seen.ticks_s[i], 1000 + want[i] + 0x7D7E / 65536.0, 1e-9);
        const auto q = testing_support::axisAngle(1, 2, 3, 0.1 * want[i]);
        for (int j = 0; j < 4; ++j)
            EXPECT_NEAR(seen.q[i][j], q[j], 1e-6);
    }
    ASSERT_EQ(seen.stars[4].size(), 6u);
    EXPECT_NEAR(seen.stars[4][5].y_px, 512.0 - 16.0, 0.05);
    EXPECT_EQ(decoder.counters().bad_truncated, 1u);
    EXPECT_EQ(decoder.counters().bad_length, 1u);
    EXPECT_EQ(decoder.counters().frames_bad, 2u);
}

TEST(TelemetryDecoder, theEscapeRuleKeepsTheSyncOutOfTheBody)
{
    const FrameDescription d = peerDescription();
    const Bytes frame = peerFrame(d, 3, 2);  // subseconds 0x7D7E: both need escaping
    EXPECT_EQ(std::count(frame.begin(), frame.end(), 0x7E), 1);
    EXPECT_EQ(frame[0], 0x7E);
}

TEST(TelemetryDecoder, memoryStaysBoundedOnAnEndlessGarbageStream)
{
    const FrameDescription d = peerDescription();
    FrameDecoder decoder(d);
    std::mt19937 random(3);
    Bytes garbage(1 << 20);
    for (auto &b : garbage)
        b = static_cast<std::uint8_t>(random());
    std::size_t frames = 0;
    decoder.feed(garbage.data(), garbage.size(), [&](const DecodedFrame &) { ++frames; });
    EXPECT_EQ(frames, 0u);  // a 16-bit CRC lets about 1 in 65536 false frames through; this seed finds none
    EXPECT_GT(decoder.counters().frames_bad, 100u);
    EXPECT_GT(decoder.counters().bytes_skipped, garbage.size() - 100);
}

TEST(TelemetryTagClock, aWrappingCounterStaysContinuousAndTheFastestFrameSetsTheOffset)
{
    TagClock clock(16);
    const double wrap_s = 4294.967296;  // a 32-bit counter at 1 MHz
    double latency = 0.0;
    std::vector<double> out;
    for (int k = 0; k < 40; ++k) {
        const double sensor_s = wrap_s - 2.0 + 0.2 * k;  // wraps after frame 10
        const double tag_s = std::fmod(sensor_s, wrap_s);
        const double delay_s = 0.003 + 0.001 * (k % 3);  // 3 to 5 ms in transit
        const double bench_s = 100.0 + (sensor_s - (wrap_s - 2.0)) + delay_s;
        out.push_back(clock.map(tag_s, wrap_s, bench_s, &latency));
        EXPECT_GE(latency, -1e-12);
        EXPECT_LE(latency, 0.002 + 1e-9);
    }
    for (std::size_t k = 3; k < out.size(); ++k)
        EXPECT_NEAR(out[k] - out[k - 1], 0.2, 1e-9) << k;
    EXPECT_NEAR(clock.offsetS() - (100.0 - (wrap_s - 2.0)), 0.003, 1e-9);
    EXPECT_EQ(clock.restarts(), 0u);
    clock.map(5.0, wrap_s, 500.0, &latency);  // a new time base: the estimate starts again
    EXPECT_EQ(clock.restarts(), 1u);
    EXPECT_NEAR(latency, 0.0, 1e-12);
    clock.map(5.2, wrap_s, 500.2, &latency);
    EXPECT_EQ(clock.restarts(), 1u);
    // A sensor reset a moment ago: its tags start again just behind, less than the jump
    // threshold away from what the old offset predicts; still a new time base.
    const double bench_s = clock.map(4.9, wrap_s, 500.45, &latency);
    EXPECT_EQ(clock.restarts(), 2u);
    EXPECT_NEAR(bench_s, 500.45, 1e-12);
}

} // namespace
} // namespace starbench::hal::telemetry
