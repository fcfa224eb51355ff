#pragma once

#include "hal/api/bench.h"

#include <QCoreApplication>
#include <QString>
#include <vector>

namespace starbench::ui {

// One line of the bench check: a device, whether it passed, and what was seen.
struct BenchCheckItem {
    QString device;
    bool pass = false;
    QString detail;
};

struct BenchCheckResult {
    std::vector<BenchCheckItem> items;
    bool allPass() const;
};

struct BenchCheckOptions {
    // A sensor's link whose bad frames, or whose dropped frames, exceed this share of its
    // frames fails the check (0.01: 1 %).
    double max_link_loss_share = 0.01;
};

// The check before a run: the turntable answers and is not faulted; the star simulator's
// single star lights; the sensor captures one full frame (its self-test) with a star on
// it, or, for a sensor that sends no pixels (telemetry), gives one valid attitude from its
// stream, and then the line "Star centroids" says where the star steps' centroids come
// from (reported by the sensor, or none); a sensor heard through a link of its own adds the
// line "Sensor link", which fails
// when the link is down or its share of bad or dropped frames exceeds the options' limit;
// the environment monitor answers. A device that throws fails its line with the
// reason; nothing is thrown. Any thread (the devices serialise their access).
class BenchCheck {
    Q_DECLARE_TR_FUNCTIONS(BenchCheck)
public:
    static BenchCheckResult run(hal::Bench &bench, const BenchCheckOptions &options = {});
};

} // namespace starbench::ui
