#pragma once

// A PDF's pages as images, rendered by poppler's pdftoppm (Debian's poppler-utils, which
// installer/setup-deps.sh installs), and the ink measured in bands of a page in
// millimetres: what the report tests check of the PDF beyond its text.

#include <QDir>
#include <QImage>
#include <QProcess>
#include <QStandardPaths>
#include <QString>
#include <QStringList>
#include <algorithm>
#include <vector>

namespace starbench::fixture {

struct RenderedPdf {
    std::vector<QImage> pages; // greyscale, one per page
    double dots_per_mm = 0.0;
    QString error; // why the pages could not be rendered, empty when they were
};

inline RenderedPdf renderPdfPages(const QString &pdf_path, const QString &out_dir, int dpi)
{
    RenderedPdf out;
    out.dots_per_mm = dpi / 25.4;
    const QString pdftoppm = QStandardPaths::findExecutable(QStringLiteral("pdftoppm"));
    if (pdftoppm.isEmpty()) {
        out.error = QStringLiteral("pdftoppm is not installed (Debian package poppler-utils)");
        return out;
    }
    const QString prefix = QDir(out_dir).filePath(QStringLiteral("page"));
    QProcess process;
    process.start(pdftoppm,
                  {QStringLiteral("-r"), QString::number(dpi), QStringLiteral("-gray"), pdf_path, prefix});
    if (!process.waitForFinished(60000) || process.exitStatus() != QProcess::NormalExit ||
        process.exitCode() != 0) {
        out.error =
            QStringLiteral("pdftoppm failed: ") + QString::fromLocal8Bit(process.readAllStandardError());
        return out;
    }
    // page-1.pgm ... or page-01.pgm ...: the number is padded to the page count's digits.
    QStringList files = QDir(out_dir).entryList({QStringLiteral("page-*.pgm")}, QDir::Files, QDir::Name);
    for (const QString &file : files) {
        QImage image(QDir(out_dir).filePath(file));
        if (image.isNull()) {
            out.error = QStringLiteral("cannot read ") + file;
            return out;
        }
        out.pages.push_back(image.convertToFormat(QImage::Format_Grayscale8));
    }
    if (out.pages.empty())
        out.error = QStringLiteral("pdftoppm wrote no page");
    return out;
}

// A pixel darker than this is ink (antialiasing's faint fringes are not).
inline constexpr int kInkBelowGrey = 200;

inline bool isInk(const QImage &page, int x, int y)
{
    return qGray(page.pixel(x, y)) < kInkBelowGrey;
}

// The rows (from the top) and columns of a page's band [top_mm, bottom_mm) x [left_mm, right_mm).
struct PixelBand {
    int top, bottom, left, right;
};

inline PixelBand band(const QImage &page, double dots_per_mm, double top_mm, double bottom_mm, double left_mm,
                      double right_mm)
{
    const auto clampTo = [](double v, int size) { return std::clamp(static_cast<int>(v + 0.5), 0, size); };
    return {clampTo(top_mm * dots_per_mm, page.height()), clampTo(bottom_mm * dots_per_mm, page.height()),
            clampTo(left_mm * dots_per_mm, page.width()), clampTo(right_mm * dots_per_mm, page.width())};
}

inline int inkPixels(const QImage &page, const PixelBand &b)
{
    int ink = 0;
    for (int y = b.top; y < b.bottom; ++y)
        for (int x = b.left; x < b.right; ++x)
            ink += isInk(page, x, y) ? 1 : 0;
    return ink;
}

// Whether each column of the band holds ink.
inline std::vector<bool> inkColumns(const QImage &page, const PixelBand &b)
{
    std::vector<bool> columns(static_cast<std::size_t>(std::max(0, b.right - b.left)), false);
    for (int x = b.left; x < b.right; ++x)
        for (int y = b.top; y < b.bottom && !columns[static_cast<std::size_t>(x - b.left)]; ++y)
            columns[static_cast<std::size_t>(x - b.left)] = isInk(page, x, y);
    return columns;
}

// The rows of the band that hold ink: the first and one past the last, or {0, 0}.
inline std::pair<int, int> inkRows(const QImage &page, const PixelBand &b)
{
    int first = -1, last = -1;
    for (int y = b.top; y < b.bottom; ++y)
        for (int x = b.left; x < b.right; ++x)
            if (isInk(page, x, y)) {
                if (first < 0)
                    first = y;
                last = y;
                break;
            }
    return first < 0 ? std::pair{0, 0} : std::pair{first, last + 1};
}

} // namespace starbench::fixture
