// Live view benchmarks: processFrame (block-max preview, stretch, full-frame detection,
// zoom and profiles) on a 2048 x 2048 16-bit frame with one star and three hot pixels,
// per stretch, and its stages alone. One core, buffers reused as LiveAcquisition does.
#include "../core/spots/spot_simulation.h"
#include "core/spots/detection.h"
#include "ui/liveview/frame_preview.h"

#include <benchmark/benchmark.h>

namespace starbench {
namespace {

hal::Frame benchFrame()
{
    test::SpotSimulator sim(3);
    hal::Frame frame;
    frame.region = {0, 0, 2048, 2048};
    frame.pixels = sim.renderFrame(2048, 2048, {{1023.7, 1022.4, 0.8, 5000.0}}, {{10, 20}, {1500, 700}, {900, 1900}},
                                   3000);
    return frame;
}

const hal::Frame &frame2048()
{
    static const hal::Frame frame = benchFrame();
    return frame;
}

void BM_LiveProcessFrame2048(benchmark::State &state)
{
    const hal::Frame &frame = frame2048();
    ui::LiveOptions options;
    options.stretch = static_cast<ui::Stretch>(state.range(0));
    ui::LiveBuffers buffers;
    std::size_t spots = 0;
    for (auto _ : state) {
        const ui::LiveFrame live = ui::processFrame(frame, options, buffers);
        spots = live.spots.size();
        benchmark::DoNotOptimize(live.preview.constBits());
    }
    state.SetLabel(ui::stretchName(options.stretch).toStdString() + ", " + std::to_string(spots) + " spot(s)");
}
BENCHMARK(BM_LiveProcessFrame2048)
    ->Arg(static_cast<int>(ui::Stretch::Linear))
    ->Arg(static_cast<int>(ui::Stretch::Log))
    ->Arg(static_cast<int>(ui::Stretch::FalseColour))
    ->Unit(benchmark::kMillisecond);

void BM_LiveReduceBlockMax2048(benchmark::State &state)
{
    const hal::Frame &frame = frame2048();
    std::vector<std::uint16_t> reduced;
    for (auto _ : state) {
        ui::reduceByBlockMax(frame, 4, reduced);
        benchmark::DoNotOptimize(reduced.data());
    }
}
BENCHMARK(BM_LiveReduceBlockMax2048)->Unit(benchmark::kMillisecond);

void BM_LiveStretch512(benchmark::State &state)
{
    std::vector<std::uint16_t> reduced;
    ui::reduceByBlockMax(frame2048(), 4, reduced);
    ui::DisplayStretcher stretcher;
    const auto stretch = static_cast<ui::Stretch>(state.range(0));
    for (auto _ : state) {
        const QImage image = stretcher.stretch(reduced.data(), 512, 512, stretch);
        benchmark::DoNotOptimize(image.constBits());
    }
    state.SetLabel(ui::stretchName(stretch).toStdString());
}
BENCHMARK(BM_LiveStretch512)
    ->Arg(static_cast<int>(ui::Stretch::Linear))
    ->Arg(static_cast<int>(ui::Stretch::Log))
    ->Arg(static_cast<int>(ui::Stretch::FalseColour))
    ->Unit(benchmark::kMillisecond);

void BM_LiveDetectThresholdedCog2048(benchmark::State &state)
{
    const hal::Frame &frame = frame2048();
    const ImageView16 view{frame.pixels.data(), 2048, 2048, 2048, 0, 0};
    DetectionOptions options;
    options.estimator = CentroidEstimator::ThresholdedCog;
    for (auto _ : state)
        benchmark::DoNotOptimize(detectSpots(view, options));
}
BENCHMARK(BM_LiveDetectThresholdedCog2048)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace starbench
