#pragma once

#include <stdexcept>
#include <string>

namespace starbench::hal {

// What a DeviceFault says about the device behind it.
enum class DeviceFaultKind {
    Failed,       // the device answered but could not do it: a refused command, a dropped frame
    Unreachable,  // the device did not answer: a timeout, a lost link, a controller not updating
};

// Thrown by a device when a command cannot be carried out: a target outside the soft
// limits, a device in its fault state, a lost link. The text names the device and why;
// the kind tells a run whether waiting for the device (Unreachable) can help.
class DeviceFault : public std::runtime_error {
public:
    explicit DeviceFault(const std::string &text, DeviceFaultKind kind = DeviceFaultKind::Failed)
        : std::runtime_error(text), kind_(kind)
    {
    }
    DeviceFaultKind kind() const { return kind_; }
    bool unreachable() const { return kind_ == DeviceFaultKind::Unreachable; }

private:
    DeviceFaultKind kind_;
};

} // namespace starbench::hal
