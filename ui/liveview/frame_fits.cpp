#include "ui/liveview/frame_fits.h"

#include "hal/files/atomic_write.h"

#include <QFile>
#include <filesystem>
#include <cmath>
#include <stdexcept>
#include <string>

namespace starbench::ui {
namespace {

// FITS text is printable ASCII: anything else becomes '?'.
std::string asciiOf(const QString &text)
{
    std::string out;
    for (QChar c : text)
        out += (c.unicode() >= 0x20 && c.unicode() <= 0x7e) ? static_cast<char>(c.unicode()) : '?';
    return out.substr(0, 68);
}

} // namespace

std::vector<FitsCard> fitsCardsOf(const hal::Frame &frame, const FrameBenchState &state, double now_bench_s)
{
    std::vector<FitsCard> cards;
    const double age_s = std::max(0.0, now_bench_s - frame.timestamp_s);
    const QDateTime observed = state.utc.toUTC().addMSecs(-static_cast<qint64>(std::llround(age_s * 1000.0)));
    cards.push_back({"DATE-OBS", observed.toString(Qt::ISODateWithMs).remove(QLatin1Char('Z')).toStdString(),
                     "UTC at mid-exposure"});
    cards.push_back({"DATE", state.utc.toUTC().toString(Qt::ISODateWithMs).remove(QLatin1Char('Z')).toStdString(),
                     "UTC when saved"});
    cards.push_back({"EXPTIME", state.exposure_ms / 1000.0, "exposure (s)"});
    cards.push_back({"GAIN", state.gain_e_per_adu, "sensor gain (e-/ADU)"});
    if (state.table_rotation_deg)
        cards.push_back({"TBLROT", *state.table_rotation_deg, "turntable rotation (deg)"});
    if (state.table_tilt_deg)
        cards.push_back({"TBLTILT", *state.table_tilt_deg, "turntable tilt (deg)"});
    if (state.lab_temperature_c)
        cards.push_back({"LABTEMP", *state.lab_temperature_c, "lab temperature (degC)"});
    if (state.sensor_temperature_c)
        cards.push_back({"CCD-TEMP", *state.sensor_temperature_c, "sensor temperature (degC)"});
    if (!state.sensor_model.isEmpty())
        cards.push_back({"INSTRUME", asciiOf(state.sensor_model), "star sensor model"});
    if (!state.sensor_serial.isEmpty())
        cards.push_back({"SERIALNO", asciiOf(state.sensor_serial), "star sensor serial number"});
    cards.push_back({"FRAMENO", static_cast<long long>(frame.sequence), "capture count of the sensor"});
    cards.push_back({"BENCHT", frame.timestamp_s, "bench clock at mid-exposure (s)"});
    cards.push_back({"XORIGIN", static_cast<long long>(frame.region.x), "detector column of the first pixel"});
    cards.push_back({"YORIGIN", static_cast<long long>(frame.region.y), "detector row of the first pixel"});
    if (!state.bench.isEmpty())
        cards.push_back({"BENCH", asciiOf(state.bench), ""});
    return cards;
}

void saveFrameAsFits(const QString &path, const hal::Frame &frame, const FrameBenchState &state, double now_bench_s)
{
    const std::string bytes =
        encodeFits16(frame.region.width, frame.region.height, frame.pixels, fitsCardsOf(frame, state, now_bench_s));
    files::writeFileAtomically(std::filesystem::path(QFile::encodeName(path).toStdString()), bytes);
}

QString defaultFitsName(std::uint64_t sequence, const QDateTime &utc)
{
    return QStringLiteral("frame-%1-%2.fits")
        .arg(sequence, 6, 10, QLatin1Char('0'))
        .arg(utc.toUTC().toString(QStringLiteral("yyyyMMdd'T'HHmmss'Z'")));
}

} // namespace starbench::ui
