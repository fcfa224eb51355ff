#pragma once

#include "hal/api/clock.h"
#include "hal/api/environment_monitor.h"
#include "hal/api/star_sensor.h"
#include "hal/api/star_simulator.h"
#include "hal/api/turntable.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace starbench::hal {

// The four devices of a test bench and the clock they share. Built only by the application's composition root;
// everything else receives references to the devices it uses.
struct Bench {
    std::string description;  // e.g. "simulated bench (profile default, seed 1)"
    std::unique_ptr<Turntable> turntable;
    std::unique_ptr<StarSimulator> star_simulator;
    std::unique_ptr<StarSensor> star_sensor;
    std::unique_ptr<EnvironmentMonitor> environment;
    std::shared_ptr<Clock> clock;
    // A simulated bench on a virtual clock: the same calls give the same data, bit for bit
    // (a resumed run may replay its committed steps to reach the same state).
    bool deterministic = false;
    // Why a run on this bench would not measure the sensor (a locally simulated sensor that
    // does not see a remote table); empty when it would. A plan on such a bench is refused
    // at the dry run unless the bench is declared a device test.
    std::string measurement_problem;
    // The star simulator's magnitude range as the bench file states it ("star_magnitude_range"):
    // it overrides the range the star simulator states of itself (StarSimulator::magnitudeRange).
    std::optional<MagnitudeRange> stated_star_magnitude_range;
    // A one-line account of the star sensor's link (frames, bad frames, latency) for a
    // sensor heard through a link of its own (telemetry); empty for the others.
    std::function<std::string()> sensor_link_report;
};

} // namespace starbench::hal
