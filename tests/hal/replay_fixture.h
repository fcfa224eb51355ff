#pragma once

#include <fitsio.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace starbench::test {

// A fresh directory of replay fixtures, removed with its files when the test ends.
class ReplayDir {
public:
    ReplayDir()
    {
        std::random_device random;
        path_ = std::filesystem::temp_directory_path()
                / ("starbench-replay-" + std::to_string(random()) + "-" + std::to_string(random()));
        std::filesystem::create_directories(path_);
    }
    ~ReplayDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ReplayDir(const ReplayDir &) = delete;
    ReplayDir &operator=(const ReplayDir &) = delete;

    const std::filesystem::path &path() const { return path_; }
    std::filesystem::path file(const std::string &name) const { return path_ / name; }

    void writeSidecar(const std::string &json) const
    {
        std::ofstream out(file("frames.json"));
        out << json;
    }

private:
    std::filesystem::path path_;
};

constexpr double kBackgroundAdu = 500.0;
constexpr double kSpotPeakAdu = 20000.0;
constexpr double kSpotSigmaPx = 1.2;

// A frame with a pixel-integrated Gaussian spot centred at (x_px, y_px) (first pixel's
// centre at (0, 0)) on a flat background with a little Gaussian read noise.
inline std::vector<std::uint16_t> spotFrame(int width, int height, double x_px, double y_px, unsigned seed)
{
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(0.0, 3.0);
    const double scale = kSpotSigmaPx * std::sqrt(2.0);
    const auto integrated = [&](double centre, int pixel) {
        return 0.5 * (std::erf((pixel + 0.5 - centre) / scale) - std::erf((pixel - 0.5 - centre) / scale));
    };
    const double amplitude = kSpotPeakAdu / (integrated(0.0, 0) * integrated(0.0, 0));
    std::vector<std::uint16_t> pixels(std::size_t(width) * std::size_t(height));
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col) {
            const double value =
                kBackgroundAdu + amplitude * integrated(x_px, col) * integrated(y_px, row) + noise(random);
            pixels[std::size_t(row) * std::size_t(width) + std::size_t(col)] =
                static_cast<std::uint16_t>(std::lround(std::clamp(value, 0.0, 65535.0)));
        }
    return pixels;
}

inline void writePng16(const std::filesystem::path &path, int width, int height,
                       const std::vector<std::uint16_t> &pixels)
{
    cv::Mat image(height, width, CV_16UC1, const_cast<std::uint16_t *>(pixels.data()));
    if (!cv::imwrite(path.string(), image))
        throw std::runtime_error("OpenCV could not write the fixture " + path.string());
}

// A 16-bit FITS image, or a cube when `planes` holds more than one frame.
inline void writeFits16(const std::filesystem::path &path, int width, int height,
                        const std::vector<std::vector<std::uint16_t>> &planes)
{
    std::vector<unsigned short> data;
    for (const auto &plane : planes)
        data.insert(data.end(), plane.begin(), plane.end());
    std::vector<long> axes{width, height};
    if (planes.size() > 1)
        axes.push_back(static_cast<long>(planes.size()));
    fitsfile *file = nullptr;
    int status = 0;
    fits_create_diskfile(&file, path.c_str(), &status);
    fits_create_img(file, USHORT_IMG, int(axes.size()), axes.data(), &status);
    fits_write_img(file, TUSHORT, 1, LONGLONG(data.size()), data.data(), &status);
    fits_close_file(file, &status);
    if (status != 0)
        throw std::runtime_error("cfitsio could not write the fixture, status " + std::to_string(status));
}

// The sidecar's fixed part for a width x height sensor: 20 ms, 2.5 e-/ADU, 18.5 degC.
inline std::string sidecarHead(int width, int height)
{
    return "{\"schema\": \"starbench.replay\", \"version\": 1, \"sensor\": {\"width_px\": " + std::to_string(width)
           + ", \"height_px\": " + std::to_string(height)
           + ", \"field_of_view_deg\": 10.0, \"adc_bits\": 16, \"saturation_adu\": 65535}, "
             "\"exposure_ms\": 20, \"gain_e_per_adu\": 2.5, \"temperature_c\": 18.5, ";
}

} // namespace starbench::test
