#pragma once

namespace starbench::hal::sim {

// The named fault modes of the simulated devices. Each makes a device fail the way the
// real one does, with the same error or state, so every error path of the engine can be
// reached in a test. Set them in a profile (`faults.*`) or at run time
// (SimWorld::setFaults).
struct FaultConfig {
    // Turntable. stall, following error and limit hit act on the next move: it stops
    // part of the way (at `move_fault_fraction` of its travel) and latches the fault.
    bool turntable_stall = false;
    bool turntable_following_error = false;
    bool turntable_limit_hit = false;
    double move_fault_fraction = 0.5;
    bool turntable_no_response = false;    // every command and status request times out
    int turntable_comm_loss_after = 0;     // after this many commands the link is lost (0: never)
    // The controller hangs at its next command: it still answers, but every status repeats
    // the one it had then (reported moving), and no move ends, until the mode is switched off.
    bool turntable_freeze = false;

    // Star sensor.
    int sensor_drop_every = 0;             // every Nth capture is dropped (0: never)
    bool sensor_stuck = false;             // captures repeat the previous frame, counter and all
    bool sensor_saturate = false;          // the star arrives 100 times brighter

    // Star simulator.
    bool lamp_failure = false;             // the star goes dark and cannot be switched on

    // Environment monitor.
    bool environment_out_of_range = false; // the lab reads 26.5 °C and 85 %RH
};

} // namespace starbench::hal::sim
