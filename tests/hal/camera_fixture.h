#pragma once

// Star frames written with OpenCV into a temporary folder, for the camera star sensor's
// tests: VideoCapture's image-sequence backend reads them back as a camera would deliver.
#include "hal/api/clock.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace starbench::test {

// The wall clock, as a real bench has it.
class SteadyClock final : public hal::Clock {
public:
    double nowS() const override
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    void sleepFor(double duration_s) override
    {
        if (duration_s > 0.0)
            std::this_thread::sleep_for(std::chrono::duration<double>(duration_s));
    }

private:
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

constexpr int kFrameWidthPx = 320;
constexpr int kFrameHeightPx = 256;
constexpr double kBackgroundAdu = 500.0;
constexpr double kPeakAdu = 20000.0;
constexpr double kSpotSigmaPx = 1.2;

struct SpotPosition {
    double x_px;
    double y_px;
};

// Where the star of frame i is: it drifts a little from frame to frame.
inline SpotPosition spotOfFrame(int i) { return {150.3 + 1.37 * i, 120.6 - 0.81 * i}; }

// A noiseless pixel-integrated Gaussian spot on a flat background, scaled to `peak`
// above `background` (first pixel's centre at (0, 0)).
inline std::vector<double> spotImage(SpotPosition spot, double background, double peak)
{
    const double scale = kSpotSigmaPx * std::sqrt(2.0);
    const auto integrated = [&](double centre, int pixel) {
        return 0.5 * (std::erf((pixel + 0.5 - centre) / scale) - std::erf((pixel - 0.5 - centre) / scale));
    };
    const double amplitude = peak / (integrated(0.0, 0) * integrated(0.0, 0));
    std::vector<double> values(std::size_t(kFrameWidthPx) * std::size_t(kFrameHeightPx));
    for (int row = 0; row < kFrameHeightPx; ++row)
        for (int col = 0; col < kFrameWidthPx; ++col)
            values[std::size_t(row) * kFrameWidthPx + std::size_t(col)] =
                background + amplitude * integrated(spot.x_px, col) * integrated(spot.y_px, row);
    return values;
}

// A fresh folder of frames, removed with them when it goes.
class CameraFrames {
public:
    CameraFrames()
    {
        std::random_device random;
        path_ = std::filesystem::temp_directory_path()
                / ("starbench-camera-" + std::to_string(random()) + "-" + std::to_string(random()));
        std::filesystem::create_directories(path_);
    }
    ~CameraFrames()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    CameraFrames(const CameraFrames &) = delete;
    CameraFrames &operator=(const CameraFrames &) = delete;

    const std::filesystem::path &path() const { return path_; }
    // The VideoCapture pattern of the frames written with `prefix`.
    std::string pattern(const std::string &prefix) const { return (path_ / (prefix + "_%03d.png")).string(); }

    // `count` 16-bit mono frames; returns their pixels.
    std::vector<std::vector<std::uint16_t>> write16(const std::string &prefix, int count) const
    {
        std::vector<std::vector<std::uint16_t>> frames;
        for (int i = 0; i < count; ++i) {
            std::vector<std::uint16_t> pixels;
            for (double v : spotImage(spotOfFrame(i), kBackgroundAdu, kPeakAdu))
                pixels.push_back(static_cast<std::uint16_t>(std::lround(std::clamp(v, 0.0, 65535.0))));
            save(prefix, i, cv::Mat(kFrameHeightPx, kFrameWidthPx, CV_16UC1, pixels.data()));
            frames.push_back(std::move(pixels));
        }
        return frames;
    }

    // `count` 8-bit mono frames (background 20, peak 200 above it); returns their pixels.
    std::vector<std::vector<std::uint8_t>> write8(const std::string &prefix, int count) const
    {
        std::vector<std::vector<std::uint8_t>> frames;
        for (int i = 0; i < count; ++i) {
            std::vector<std::uint8_t> pixels;
            for (double v : spotImage(spotOfFrame(i), 20.0, 200.0))
                pixels.push_back(static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0))));
            save(prefix, i, cv::Mat(kFrameHeightPx, kFrameWidthPx, CV_8UC1, pixels.data()));
            frames.push_back(std::move(pixels));
        }
        return frames;
    }

    // One 8-bit colour frame of a single BGR value.
    void writeColour(const std::string &prefix, std::uint8_t blue, std::uint8_t green, std::uint8_t red) const
    {
        save(prefix, 0, cv::Mat(kFrameHeightPx, kFrameWidthPx, CV_8UC3, cv::Scalar(blue, green, red)));
    }

private:
    void save(const std::string &prefix, int index, const cv::Mat &image) const
    {
        const std::string file = cv::format(pattern(prefix).c_str(), index);
        if (!cv::imwrite(file, image))
            throw std::runtime_error("cannot write " + file);
    }

    std::filesystem::path path_;
};

} // namespace starbench::test
