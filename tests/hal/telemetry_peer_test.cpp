// Peer check: a sensor written in Python with pyserial, sharing no code with StarBench,
// sends the peer-format of tests/data/telemetry over a null-modem pair of pseudo-terminals,
// with bad frames of every kind among the good ones. StarBench decodes every good frame,
// exactly as sent, and no bad one, and counts the bad ones by reason.
#include "hal/telemetry/frame_decoder.h"
#include "hal/telemetry/transport.h"
#include "telemetry_fixture.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <gtest/gtest.h>
#include <mutex>
#include <thread>

namespace starbench::hal::telemetry {
namespace {

using namespace std::chrono_literals;

struct Frame {
    int sequence = 0;
    double seconds = 0.0;
    std::array<double, 4> q_wxyz{};
    bool valid = false;
    int used = 0;
    std::vector<DecodedStar> stars;
};

std::string runEmitter(const std::string &device)
{
    const std::string command = std::string("/usr/bin/python3 ") + STARBENCH_TELEMETRY_EMITTER + " " + device + " 15";
    FILE *p = ::popen(command.c_str(), "r");
    if (!p)
        return {};
    std::string out;
    char buffer[4096];
    while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, p))
        out.append(buffer, n);
    const int status = ::pclose(p);
    return status == 0 ? out : std::string();
}

TEST(TelemetryPeer, aPythonSensorsGoodFramesAreAllDecodedAndItsBadOnesNone)
{
    testing_support::NullModem cable;
    TransportConfig link;
    link.kind = TransportConfig::Kind::Serial;
    link.device = cable.endA();
    link.baud = 115200;
    auto transport = openTransport(link);
    const FrameDescription d = testing_support::peerDescription();
    FrameDecoder decoder(d);

    std::mutex mutex;
    std::condition_variable progressed;
    std::vector<Frame> frames;
    std::size_t received = 0;
    std::atomic<bool> stop{false};
    const std::size_t sequence_field = 6;
    ASSERT_EQ(d.fields[sequence_field].name, "sequence");
    std::thread reader([&] {
        std::uint8_t buffer[512];
        while (!stop) {
            const std::size_t n = transport->read(buffer, sizeof buffer, 50ms);
            std::lock_guard lock(mutex);
            decoder.feed(buffer, n, [&](const DecodedFrame &f) {
                frames.push_back({static_cast<int>(f.values[sequence_field]), f.tag_s, f.q_wxyz, f.valid, f.star_count, f.stars});
            });
            received += n;
            progressed.notify_all();
        }
    });

    const std::string out = runEmitter(cable.endB());
    ASSERT_FALSE(out.empty()) << "the emitter failed";
    const QJsonObject sent = QJsonDocument::fromJson(QByteArray::fromStdString(out)).object();
    const auto total = static_cast<std::size_t>(sent.value("bytes").toDouble());
    {
        std::unique_lock lock(mutex);
        progressed.wait_for(lock, 10s, [&] { return received >= total; });
    }
    stop = true;
    reader.join();
    ASSERT_EQ(received, total);

    const QJsonArray good = sent.value("good").toArray();
    const QJsonObject bad = sent.value("bad").toObject();
    ASSERT_EQ(good.size(), 35);  // 60 frames, 25 of them bad or lost
    ASSERT_EQ(frames.size(), static_cast<std::size_t>(good.size()));
    for (int i = 0; i < good.size(); ++i) {
        const QJsonObject g = good[i].toObject();
        const Frame &f = frames[static_cast<std::size_t>(i)];
        EXPECT_EQ(f.sequence, g.value("sequence").toInt()) << i;
        EXPECT_NEAR(f.seconds, g.value("seconds").toDouble() + g.value("subseconds").toDouble() / 65536.0, 1e-12) << i;
        const QJsonArray q = g.value("q_xyzw").toArray();
        // as sent in f32; normalised on reading, so equal to float precision
        EXPECT_NEAR(f.q_wxyz[0], q[3].toDouble(), 2e-7) << i;
        EXPECT_NEAR(f.q_wxyz[1], q[0].toDouble(), 2e-7) << i;
        EXPECT_NEAR(f.q_wxyz[2], q[1].toDouble(), 2e-7) << i;
        EXPECT_NEAR(f.q_wxyz[3], q[2].toDouble(), 2e-7) << i;
        EXPECT_TRUE(f.valid);
        EXPECT_EQ(f.used, g.value("used").toInt());
        const QJsonArray stars = g.value("stars").toArray();
        ASSERT_EQ(f.stars.size(), static_cast<std::size_t>(stars.size())) << i;
        for (int s = 0; s < stars.size(); ++s) {
            const QJsonArray star = stars[s].toArray();
            EXPECT_NEAR(f.stars[static_cast<std::size_t>(s)].x_px, star[0].toDouble(), 1e-9);
            EXPECT_NEAR(f.stars[static_cast<std::size_t>(s)].y_px, star[1].toDouble(), 1e-9);
            EXPECT_NEAR(f.stars[static_cast<std::size_t>(s)].values[2], star[2].toDouble(), 1e-9);
        }
    }
    const DecoderCounters &c = decoder.counters();
    EXPECT_EQ(c.frames_good, 35u);
    EXPECT_EQ(c.bad_check, static_cast<std::uint64_t>(bad.value("check").toInt()));
    EXPECT_EQ(c.bad_truncated, static_cast<std::uint64_t>(bad.value("truncated").toInt()));
    EXPECT_EQ(c.bad_length, static_cast<std::uint64_t>(bad.value("length").toInt()));
    EXPECT_EQ(c.bad_check, 10u);
    EXPECT_EQ(c.bad_truncated, 5u);
    EXPECT_EQ(c.bad_length, 5u);
    EXPECT_EQ(c.frames_bad, 20u);  // the 5 frames with a lost sync are never seen as frames
    EXPECT_EQ(sent.value("lost").toInt(), 5);
    EXPECT_GT(c.bytes_skipped, 5u * 31u);
}

} // namespace
} // namespace starbench::hal::telemetry
