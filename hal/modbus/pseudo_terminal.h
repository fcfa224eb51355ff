#pragma once

#include <string>

namespace starbench::hal::modbus {

// A pseudo-terminal pair in raw mode: the server reads and writes the master end; a
// client opens `device` as its serial port. The server keeps the slave end open too, so
// a client closing and reopening the port is not a hang-up on the master.
struct PseudoTerminal {
    int master_fd = -1;
    int slave_fd = -1;
    std::string device;  // "/dev/pts/4"
};

// Throws std::runtime_error saying why no pseudo-terminal could be had.
PseudoTerminal openPseudoTerminal();
void closePseudoTerminal(PseudoTerminal &terminal);

} // namespace starbench::hal::modbus
