#include "app/cli/spots_command.h"

#include "core/imageio/image_file_error.h"
#include "core/imageio/image_reader.h"
#include "core/spots/detection.h"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <exception>

namespace starbench::app {
namespace {

QJsonArray flagNames(std::uint32_t flags)
{
    QJsonArray names;
    const struct {
        std::uint32_t bit;
        const char *name;
    } known[] = {{kSpotSaturated, "saturated"},
                 {kSpotHotPixel, "hot_pixel"},
                 {kSpotTouchesEdge, "touches_edge"},
                 {kSpotBadPixel, "bad_pixel"}};
    for (const auto &k : known)
        if (flags & k.bit)
            names.append(QString::fromLatin1(k.name));
    return names;
}

QJsonObject spotToJson(const SpotMeasurement &s)
{
    return {{QStringLiteral("x"), s.x_px},
            {QStringLiteral("y"), s.y_px},
            {QStringLiteral("sigma_x"), s.sigma_x_px},
            {QStringLiteral("sigma_y"), s.sigma_y_px},
            {QStringLiteral("energy"), s.energy_adu},
            {QStringLiteral("peak"), s.peak_adu},
            {QStringLiteral("snr"), s.snr},
            {QStringLiteral("flags"), flagNames(s.flags)}};
}

void printTable(const QString &source, const Image16 &image, const DetectionResult &r, QTextStream &out)
{
    out << source << ": " << image.width << " x " << image.height << " px, " << r.spots.size()
        << " spots, background " << QString::number(r.background_adu, 'f', 1) << " ADU, noise "
        << QString::number(r.noise_adu, 'f', 2) << " ADU\n";
    if (r.spots.empty())
        return;
    out << QStringLiteral("  %1 %2 %3 %4 %5  %6\n")
               .arg(QStringLiteral("x (px)"), 11)
               .arg(QStringLiteral("y (px)"), 11)
               .arg(QStringLiteral("energy"), 10)
               .arg(QStringLiteral("peak"), 8)
               .arg(QStringLiteral("SNR"), 7)
               .arg(QStringLiteral("flags"));
    for (const SpotMeasurement &s : r.spots) {
        QStringList flags;
        for (const auto &f : flagNames(s.flags))
            flags << f.toString();
        out << QStringLiteral("  %1 %2 %3 %4 %5  %6\n")
                   .arg(s.x_px, 11, 'f', 4)
                   .arg(s.y_px, 11, 'f', 4)
                   .arg(s.energy_adu, 10, 'f', 0)
                   .arg(s.peak_adu, 8, 'f', 0)
                   .arg(s.snr, 7, 'f', 1)
                   .arg(flags.isEmpty() ? QStringLiteral("-") : flags.join(','));
    }
}

} // namespace

int runSpotsCommand(const QStringList &arguments, QTextStream &out, QTextStream &err)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Detects and centroids the star spots of image files (FITS, 8/16-bit PNG and TIFF, PGM).\n"
        "Pixel coordinates: the centre of the first pixel is (0, 0); x along the row, y down the columns.\n"
        "Exit codes: 0 every image measured, 2 an option or an image file was bad (the others are still measured)."));
    parser.addHelpOption();
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON instead of a table."));
    const QCommandLineOption estimator(QStringLiteral("estimator"),
                                       QString::fromStdString("Centroid estimator: " + kCentroidEstimatorNames.known() + "."),
                                       QStringLiteral("name"), QStringLiteral("iwc"));
    const QCommandLineOption threshold(QStringLiteral("threshold"),
                                       QStringLiteral("Detection threshold in noise sigmas above the background."),
                                       QStringLiteral("k"), QStringLiteral("5"));
    const QCommandLineOption min_area(QStringLiteral("min-area"), QStringLiteral("Smallest spot, in pixels."),
                                      QStringLiteral("n"), QStringLiteral("3"));
    parser.addOptions({json, estimator, threshold, min_area});
    parser.addPositionalArgument(QStringLiteral("images"), QStringLiteral("Image files."), QStringLiteral("IMAGE..."));

    if (!parser.parse(arguments)) {
        err << "starbench spots: " << parser.errorText() << "\n";
        return 2;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        out << parser.helpText();
        return 0;
    }
    const QStringList images = parser.positionalArguments();
    if (images.isEmpty()) {
        err << "starbench spots: no image given\nTry 'starbench spots --help'.\n";
        return 2;
    }

    DetectionOptions options;
    bool ok = false;
    options.threshold_sigma = parser.value(threshold).toDouble(&ok);
    if (!ok || !(options.threshold_sigma > 0.0)) {
        err << "starbench spots: --threshold must be a positive number, got \"" << parser.value(threshold) << "\"\n";
        return 2;
    }
    options.min_area_px = parser.value(min_area).toInt(&ok);
    if (!ok || options.min_area_px < 1) {
        err << "starbench spots: --min-area must be an integer >= 1, got \"" << parser.value(min_area) << "\"\n";
        return 2;
    }
    try {
        options.estimator = kCentroidEstimatorNames.parse(parser.value(estimator).toStdString(), "--estimator");
    } catch (const std::exception &e) {
        err << "starbench spots: " << e.what() << "\n";
        return 2;
    }

    QJsonArray results;
    int bad_files = 0;  // unreadable, missing, not an image: bad input (exit 2)
    int failures = 0;   // anything else (exit 1)
    for (const QString &path : images) {
        try {
            const std::vector<Image16> frames = readImageFrames(path.toStdString());
            for (const Image16 &image : frames) {
                const DetectionResult r = detectSpots(image.view(), options);
                const QString source = frames.size() > 1 ? QStringLiteral("%1[%2]").arg(path).arg(image.frame_index) : path;
                if (!parser.isSet(json)) {
                    printTable(source, image, r, out);
                    continue;
                }
                QJsonArray spots;
                for (const SpotMeasurement &s : r.spots)
                    spots.append(spotToJson(s));
                results.append(QJsonObject{{QStringLiteral("path"), path},
                                           {QStringLiteral("frame"), image.frame_index},
                                           {QStringLiteral("width"), image.width},
                                           {QStringLiteral("height"), image.height},
                                           {QStringLiteral("background_adu"), r.background_adu},
                                           {QStringLiteral("noise_adu"), r.noise_adu},
                                           {QStringLiteral("spots"), spots}});
            }
        } catch (const ImageFileError &e) {
            // One bad file does not stop the others; the exit code says one was bad.
            err << "starbench spots: " << e.what() << "\n";  // what() starts with the path
            ++bad_files;
        } catch (const std::exception &e) {
            err << "starbench spots: " << path << ": " << e.what() << "\n";
            ++failures;
        }
    }
    if (parser.isSet(json)) {
        const QJsonObject doc{{QStringLiteral("format"), QStringLiteral("starbench-spots")},
                              {QStringLiteral("format_version"), 1},
                              {QStringLiteral("pixel_origin"), QStringLiteral("centre of the first pixel at (0, 0)")},
                              {QStringLiteral("estimator"), QString::fromLatin1(estimatorName(options.estimator).data(),
                                                                     static_cast<qsizetype>(estimatorName(options.estimator).size()))},
                              {QStringLiteral("threshold_sigma"), options.threshold_sigma},
                              {QStringLiteral("images"), results}};
        out << QJsonDocument(doc).toJson(QJsonDocument::Indented);
    }
    return bad_files > 0 ? 2 : failures > 0 ? 1 : 0;
}

} // namespace starbench::app
