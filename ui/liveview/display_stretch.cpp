#include "ui/liveview/display_stretch.h"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>

namespace starbench::ui {

QString stretchName(Stretch stretch)
{
    switch (stretch) {
    case Stretch::Linear:
        return QCoreApplication::translate("starbench::ui::Stretch", "linear");
    case Stretch::Log:
        return QCoreApplication::translate("starbench::ui::Stretch", "log");
    case Stretch::FalseColour:
        return QCoreApplication::translate("starbench::ui::Stretch", "false colour");
    }
    return {};
}

QRgb falseColour(int level)
{
    const int l3 = 3 * std::clamp(level, 0, 255);
    return qRgb(std::min(255, l3), std::clamp(l3 - 255, 0, 255), std::clamp(l3 - 510, 0, 255));
}

int stretchLevel(Stretch stretch, std::uint16_t value, std::uint16_t lo, std::uint16_t hi)
{
    const double span = std::max(1.0, static_cast<double>(hi) - static_cast<double>(lo));
    const double v = std::clamp(static_cast<double>(value) - lo, 0.0, span);
    const double t = stretch == Stretch::Linear ? v / span : std::log1p(v) / std::log1p(span);
    return static_cast<int>(std::floor(255.0 * t + 0.5));
}

void DisplayStretcher::buildTable(Stretch stretch, std::uint16_t lo, std::uint16_t hi, DisplayLevels levels)
{
    colours_.resize(static_cast<std::size_t>(hi - lo) + 1);
    for (std::size_t i = 0; i < colours_.size(); ++i) {
        const int level = stretchLevel(stretch, static_cast<std::uint16_t>(lo + i), levels.black_adu, levels.white_adu);
        colours_[i] = stretch == Stretch::FalseColour ? falseColour(level) : qRgb(level, level, level);
    }
    table_stretch_ = stretch;
    table_lo_ = lo;
    table_hi_ = hi;
    table_levels_ = levels;
    table_valid_ = true;
}

QImage DisplayStretcher::stretch(const std::uint16_t *values, int width, int height, Stretch stretch,
                                 std::optional<DisplayLevels> levels)
{
    if (values == nullptr || width <= 0 || height <= 0)
        return {};
    const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    const auto [lo_it, hi_it] = std::minmax_element(values, values + count);
    const DisplayLevels used = levels.value_or(DisplayLevels{*lo_it, *hi_it});
    if (!table_valid_ || stretch != table_stretch_ || *lo_it != table_lo_ || *hi_it != table_hi_
        || used.black_adu != table_levels_.black_adu || used.white_adu != table_levels_.white_adu)
        buildTable(stretch, *lo_it, *hi_it, used);

    QImage image(width, height, QImage::Format_RGB32);
    const QRgb *table = colours_.data();
    const std::uint16_t lo = table_lo_;
    for (int r = 0; r < height; ++r) {
        auto *line = reinterpret_cast<QRgb *>(image.scanLine(r));
        const std::uint16_t *src = values + static_cast<std::size_t>(r) * static_cast<std::size_t>(width);
        for (int c = 0; c < width; ++c)
            line[c] = table[src[c] - lo];
    }
    return image;
}

} // namespace starbench::ui
