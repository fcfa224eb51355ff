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

// The check before a run: the turntable answers and is not faulted; the star simulator's
// single star lights; the sensor captures one full frame (its self-test) with a star on
// it; the environment monitor answers. A device that throws fails its line with the
// reason; nothing is thrown. Any thread (the devices serialise their access).
class BenchCheck {
    Q_DECLARE_TR_FUNCTIONS(BenchCheck)
public:
    static BenchCheckResult run(hal::Bench &bench);
};

} // namespace starbench::ui
