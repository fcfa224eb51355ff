#pragma once

#include <stdexcept>
#include <string>

namespace starbench::hal {

// Thrown by a device when a command cannot be carried out: a target outside the soft
// limits, a device in its fault state, a lost link. The text names the device and why.
class DeviceFault : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace starbench::hal
