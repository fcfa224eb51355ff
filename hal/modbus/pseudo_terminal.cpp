#include "hal/modbus/pseudo_terminal.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <termios.h>
#include <unistd.h>

namespace starbench::hal::modbus {
namespace {

[[noreturn]] void fail(const char *step, int err, PseudoTerminal &t)
{
    closePseudoTerminal(t);
    throw std::runtime_error(std::string("cannot open a pseudo-terminal (") + step + "): " + std::strerror(err));
}

} // namespace

PseudoTerminal openPseudoTerminal()
{
    PseudoTerminal t;
    t.master_fd = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (t.master_fd < 0)
        fail("posix_openpt", errno, t);
    if (grantpt(t.master_fd) != 0)
        fail("grantpt", errno, t);
    if (unlockpt(t.master_fd) != 0)
        fail("unlockpt", errno, t);
    char name[128];
    if (ptsname_r(t.master_fd, name, sizeof name) != 0)
        fail("ptsname", errno, t);
    t.device = name;
    t.slave_fd = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC);
    if (t.slave_fd < 0)
        fail("open the terminal", errno, t);
    // Raw both ways until a client sets its own framing: an echo would hand the server
    // its own replies back as requests.
    termios raw{};
    if (tcgetattr(t.slave_fd, &raw) != 0)
        fail("tcgetattr", errno, t);
    cfmakeraw(&raw);
    if (tcsetattr(t.slave_fd, TCSANOW, &raw) != 0)
        fail("tcsetattr", errno, t);
    return t;
}

void closePseudoTerminal(PseudoTerminal &t)
{
    if (t.slave_fd >= 0)
        ::close(t.slave_fd);
    if (t.master_fd >= 0)
        ::close(t.master_fd);
    t.slave_fd = t.master_fd = -1;
}

} // namespace starbench::hal::modbus
