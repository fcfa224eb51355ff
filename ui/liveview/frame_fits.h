#pragma once

#include "core/imageio/fits_writer.h"
#include "hal/api/star_sensor.h"

#include <QDateTime>
#include <QString>
#include <optional>
#include <vector>

namespace starbench::ui {

// The bench's state when a frame is saved, for its FITS header; what is not known stays empty.
struct FrameBenchState {
    QDateTime utc;                            // when the frame was saved (DATE-OBS is the capture's)
    double exposure_ms = 0.0;
    double gain_e_per_adu = 0.0;
    std::optional<double> table_rotation_deg;
    std::optional<double> table_tilt_deg;
    std::optional<double> lab_temperature_c;
    std::optional<double> sensor_temperature_c;
    QString sensor_model;
    QString sensor_serial;
    QString bench;                             // the bench description
};

// The header cards of a saved live frame: DATE-OBS (UTC of mid-exposure: the save time
// less the frame's age on the bench clock), EXPTIME (s), GAIN (e-/ADU), TBLROT and
// TBLTILT (deg), LABTEMP and CCD-TEMP (degC), INSTRUME and SERIALNO when known, FRAMENO,
// BENCHT (the bench clock, s), XORIGIN/YORIGIN (the region's first pixel) and BENCH.
// `now_bench_s` is the bench clock at the save.
std::vector<FitsCard> fitsCardsOf(const hal::Frame &frame, const FrameBenchState &state, double now_bench_s);

// Writes the frame with those cards (encodeFits16), whole or not at all
// (files::writeFileAtomically). Throws std::runtime_error naming the file, or what was
// wrong with the frame.
void saveFrameAsFits(const QString &path, const hal::Frame &frame, const FrameBenchState &state, double now_bench_s);

// "frame-000042-20261224T213000Z.fits"
QString defaultFitsName(std::uint64_t sequence, const QDateTime &utc);

} // namespace starbench::ui
