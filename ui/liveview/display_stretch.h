#pragma once

#include <QImage>
#include <QString>

#include "ui/liveview/display_levels.h"
#include <cstdint>
#include <optional>
#include <vector>

namespace starbench::ui {

// How 16-bit pixels become display pixels. Every stretch maps the image's lowest value
// lo to level 0 and its highest hi to level 255, with span = max(1, hi - lo):
//   Linear      level = round(255 (v - lo) / span), grey (level, level, level)
//   Log         level = round(255 ln(1 + v - lo) / ln(1 + span)), grey
//   FalseColour the Log level through the "hot" colour map (falseColour), so the faint
//               wings and the core of a star are both readable.
// Images come out as QImage::Format_RGB32, which the UI thread paints without converting.
enum class Stretch { Linear, Log, FalseColour };

QString stretchName(Stretch stretch);

// The "hot" colour map of a level 0..255: black, then red rising (0..85), then green
// (85..170), then blue (170..255): r = min(255, 3L), g = clamp(3L - 255, 0, 255),
// b = clamp(3L - 510, 0, 255). Level 85 is pure red, 170 yellow, 255 white.
QRgb falseColour(int level);

// The display level of one value, as the stretches above define it (the reference the
// lookup tables are built from).
int stretchLevel(Stretch stretch, std::uint16_t value, std::uint16_t lo, std::uint16_t hi);

// Stretches 16-bit images to display images through a lookup table of the colours of
// the values lo..hi, so the per-pixel work is one table read whatever the stretch (no
// logarithm per pixel). The table is rebuilt only when lo, hi or the stretch change.
// Not thread-safe: one per worker.
class DisplayStretcher {
public:
    // `values` holds width * height pixels, row major; an empty image gives a null QImage.
    // Without levels the image's own lowest and highest values are black and white; with
    // them, black_adu and white_adu take the place of lo and hi in the formulas above
    // (values outside clamp to level 0 or 255).
    QImage stretch(const std::uint16_t *values, int width, int height, Stretch stretch,
                   std::optional<DisplayLevels> levels = std::nullopt);

private:
    void buildTable(Stretch stretch, std::uint16_t lo, std::uint16_t hi, DisplayLevels levels);

    std::vector<QRgb> colours_;  // colour of the value lo + i
    Stretch table_stretch_ = Stretch::Linear;
    std::uint16_t table_lo_ = 0;
    std::uint16_t table_hi_ = 0;
    DisplayLevels table_levels_;
    bool table_valid_ = false;
};

} // namespace starbench::ui
