// Telemetry benchmarks: the decoder's rate on 64-byte simd-attitude frames with their
// CRC-16 (one core), the same with the escaped, length-framed peer format, and the latency
// from a frame's last byte written into a pseudo-terminal to its sample's stamp and to its
// return from the telemetry star sensor's nextAttitude(), on the bench clock, with the
// reader thread at the normal priority and at SCHED_FIFO.
#include "hal/modbus/modbus_backends.h"
#include "hal/modbus/pseudo_terminal.h"
#include "hal/telemetry/frame_decoder.h"
#include "hal/telemetry/frame_encoder.h"
#include "hal/telemetry/telemetry_star_sensor.h"

#include <algorithm>
#include <atomic>
#include <benchmark/benchmark.h>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <unistd.h>

namespace starbench::hal::telemetry {
namespace {

FrameContent content(int k)
{
    FrameContent c;
    const double a = 0.001 * k;
    c.q_wxyz = {std::cos(a), 0.6 * std::sin(a), 0.0, 0.8 * std::sin(a)};
    c.values = {{"mode", 2}, {"ticks", 200000.0 * k}, {"stars_used", 4}, {"temperature_c", 20.0}};
    for (int s = 0; s < 4; ++s)
        c.stars.push_back({{"x_px", 100.0 + s + 0.01 * k}, {"y_px", 200.0 + s}});
    return c;
}

void BM_TelemetryDecode64ByteFrameCrc16(benchmark::State &state)
{
    const FrameDescription d = loadNamedDescription("simd-attitude");
    std::vector<std::uint8_t> stream;
    constexpr int kFrames = 1024;
    for (int k = 0; k < kFrames; ++k) {
        const auto f = encodeFrame(d, content(k));
        stream.insert(stream.end(), f.begin(), f.end());
    }
    FrameDecoder decoder(d);
    std::size_t frames = 0;
    double sum = 0.0;
    const std::size_t piece = static_cast<std::size_t>(state.range(0));
    for (auto _ : state) {
        for (std::size_t i = 0; i < stream.size(); i += piece)
            decoder.feed(stream.data() + i, std::min(piece, stream.size() - i), [&](const DecodedFrame &f) {
                ++frames;
                sum += f.q_wxyz[0] + f.stars[3].x_px;
            });
    }
    benchmark::DoNotOptimize(sum);
    if (decoder.counters().frames_bad != 0 || frames != static_cast<std::size_t>(state.iterations()) * kFrames)
        state.SkipWithError("frames lost");
    state.SetItemsProcessed(static_cast<std::int64_t>(frames));
    state.SetBytesProcessed(static_cast<std::int64_t>(frames * 64));
    state.SetLabel("frames/s = items_per_second; read " + std::to_string(piece) + " bytes at a time");
}
BENCHMARK(BM_TelemetryDecode64ByteFrameCrc16)->Arg(64)->Arg(4096)->Unit(benchmark::kMicrosecond);

void BM_TelemetryDecodeEscapedLengthFramed(benchmark::State &state)
{
    const FrameDescription d = parseFrameDescription(R"({"schema": "starbench.telemetry", "version": 1, "name": "esc",
        "byte_order": "little", "detector": {"width_px": 1024, "height_px": 1024, "field_of_view_deg": 15},
        "framing": {"sync": "7E", "length": {"at": 1, "type": "u8", "adds": 2, "min": 43, "max": 80},
                    "escape": {"marker": "7D", "xor": "20"}},
        "check": {"algorithm": "crc32", "from": 1, "byte_order": "little"},
        "fields": [{"name": "q", "at": 2, "type": "quaternion", "element": "f64"},
                   {"name": "t", "at": 34, "type": "u32"}, {"name": "n", "at": 38, "type": "u8"}],
        "stars": {"count": "n", "at": 39, "stride": 8, "max": 4,
                  "fields": [{"name": "x_px", "at": 0, "type": "f32"}, {"name": "y_px", "at": 4, "type": "f32"}]},
        "attitude": {"quaternion": "q", "time": {"counter": "t", "rate_hz": 1000}}})",
                                                     "esc");
    std::vector<std::uint8_t> stream;
    constexpr int kFrames = 1024;
    for (int k = 0; k < kFrames; ++k) {
        FrameContent c = content(k);
        c.values = {{"t", 126.0 + k}};  // 0x7E and 0x7D show up to be escaped
        const auto f = encodeFrame(d, c);
        stream.insert(stream.end(), f.begin(), f.end());
    }
    FrameDecoder decoder(d);
    std::size_t frames = 0;
    for (auto _ : state)
        decoder.feed(stream.data(), stream.size(), [&](const DecodedFrame &) { ++frames; });
    if (decoder.counters().frames_bad != 0 || frames != static_cast<std::size_t>(state.iterations()) * kFrames)
        state.SkipWithError("frames lost");
    state.SetItemsProcessed(static_cast<std::int64_t>(frames));
    state.SetLabel("75-byte frames, CRC-32, escaped, byte by byte");
}
BENCHMARK(BM_TelemetryDecodeEscapedLengthFramed)->Unit(benchmark::kMicrosecond);

// A frame written into the pty every millisecond; a consumer waiting in nextAttitude()
// takes each sample. Two latencies from the instant before write() of the frame (its last
// byte), on the bench clock:
// - stamp: to the sample's bench-clock stamp, the reader's arrival time (the description's
//   time tag is left out, so the stamp is the arrival), which is what the measurement uses;
// - delivery: to nextAttitude() returning in the consumer, a thread at the normal priority
//   as the runner's is, which adds its own wake-up.
// Args: frames, the reader's SCHED_FIFO priority (0: the normal scheduler; above 0 needs
// CAP_SYS_NICE, else the benchmark reports the refusal).
void BM_TelemetryLatencyLastByteToSampleOverPty(benchmark::State &state)
{
    modbus::PseudoTerminal pty = modbus::openPseudoTerminal();
    TelemetrySensorConfig config;
    config.description = loadNamedDescription("simd-attitude");
    config.description.attitude.counter.clear();  // stamped on arrival
    config.transport.device = pty.device;
    config.transport.baud = 921600;
    config.clock = modbus::makeRealTimeClock();
    config.realtime_priority = static_cast<int>(state.range(1));
    const std::shared_ptr<Clock> clock = config.clock;
    std::unique_ptr<TelemetryStarSensor> sensor;
    try {
        sensor = openTelemetrySensor(config);
    } catch (const std::exception &e) {
        modbus::closePseudoTerminal(pty);
        state.SkipWithError(e.what());
        return;
    }
    const int frames = static_cast<int>(state.range(0));
    std::vector<double> written_s(static_cast<std::size_t>(frames) + 1, 0.0);
    std::vector<double> stamp_s, delivery_s;
    std::mutex mutex;
    std::atomic<bool> done{false};
    for (auto _ : state) {
        stamp_s.clear();
        delivery_s.clear();
        done = false;
        std::thread consumer([&] {
            while (!done) {
                AttitudeSample s;
                try {
                    s = sensor->nextAttitude();
                } catch (const std::exception &) {
                    return;
                }
                const double t = clock->nowS();
                const auto stars = sensor->lastStars();
                if (stars.empty())
                    continue;
                const int k = static_cast<int>(std::lround((stars[0].x_px - 100.0) * 100.0));  // x = 100 + 0.01 k
                std::lock_guard lock(mutex);
                if (k >= 0 && k < frames && written_s[static_cast<std::size_t>(k)] > 0) {
                    stamp_s.push_back(s.timestamp_s - written_s[static_cast<std::size_t>(k)]);
                    delivery_s.push_back(t - written_s[static_cast<std::size_t>(k)]);
                }
            }
        });
        const FrameDescription &d = config.description;
        for (int k = 0; k < frames; ++k) {
            const auto f = encodeFrame(d, content(k));
            {
                std::lock_guard lock(mutex);
                // Before write(): a reader with a higher priority may stamp the frame before
                // write() returns to this thread.
                written_s[static_cast<std::size_t>(k)] = clock->nowS();
                if (::write(pty.master_fd, f.data(), f.size()) != static_cast<ssize_t>(f.size()))
                    break;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));  // the sensor's pace: 1 kHz
        }
        done = true;
        // one more frame releases the consumer's last wait
        const auto f = encodeFrame(d, content(frames));
        [[maybe_unused]] const ssize_t n = ::write(pty.master_fd, f.data(), f.size());
        consumer.join();
    }
    if (stamp_s.empty()) {
        modbus::closePseudoTerminal(pty);
        state.SkipWithError("no sample");
        return;
    }
    auto pct = [](std::vector<double> &v, double p) {
        std::sort(v.begin(), v.end());
        return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))] * 1e6;
    };
    state.counters["samples"] = static_cast<double>(stamp_s.size());
    state.counters["stamp_p50_us"] = pct(stamp_s, 0.50);
    state.counters["stamp_p99_us"] = pct(stamp_s, 0.99);
    state.counters["stamp_max_us"] = stamp_s.back() * 1e6;
    state.counters["delivery_p50_us"] = pct(delivery_s, 0.50);
    state.counters["delivery_p99_us"] = pct(delivery_s, 0.99);
    state.counters["delivery_max_us"] = delivery_s.back() * 1e6;
    state.SetLabel(config.realtime_priority > 0 ? "reader SCHED_FIFO " + std::to_string(config.realtime_priority)
                                                : "reader at the normal priority");
    sensor.reset();
    modbus::closePseudoTerminal(pty);
}
BENCHMARK(BM_TelemetryLatencyLastByteToSampleOverPty)
    ->Args({2000, 0})
    ->Args({2000, 50})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

} // namespace
} // namespace starbench::hal::telemetry
