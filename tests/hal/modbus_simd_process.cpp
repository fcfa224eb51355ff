#include "modbus_simd_process.h"

#include "hal/api/device_fault.h"

#include <arpa/inet.h>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <regex>
#include <stdexcept>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace starbench::testing_support {
namespace {

using SteadyClock = std::chrono::steady_clock;

struct Spawned {
    pid_t pid;
    int out_fd;  // the child's stdout and stderr
    int in_fd;   // the child's stdin (-1 unless asked for)
};

Spawned spawn(const std::vector<std::string> &argv, bool with_stdin)
{
    int out[2];
    int in[2] = {-1, -1};
    if (pipe2(out, O_CLOEXEC) != 0 || (with_stdin && pipe2(in, O_CLOEXEC) != 0))
        throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    std::vector<char *> args;
    for (const std::string &a : argv)
        args.push_back(const_cast<char *>(a.c_str()));
    args.push_back(nullptr);
    const pid_t parent = getpid();
    const pid_t pid = fork();
    if (pid < 0)
        throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        // Only async-signal-safe calls here. A test that dies takes its simd with it.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent)
            _exit(127);
        dup2(out[1], 1);
        dup2(out[1], 2);
        if (with_stdin)
            dup2(in[0], 0);
        execv(args[0], args.data());
        _exit(127);
    }
    ::close(out[1]);
    if (with_stdin)
        ::close(in[0]);
    return {pid, out[0], with_stdin ? in[1] : -1};
}

// Appends what the pipe has within `wait`; false at end of file.
bool readSome(int fd, std::string &into, std::chrono::milliseconds wait)
{
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(wait.count())) <= 0)
        return true;
    char buffer[4096];
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n <= 0)
        return false;
    into.append(buffer, static_cast<std::size_t>(n));
    return true;
}

int exitCodeOf(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }

// Waits for the child until `deadline`; SIGKILL after it.
int reap(pid_t pid, SteadyClock::time_point deadline)
{
    int status = 0;
    while (SteadyClock::now() < deadline) {
        if (waitpid(pid, &status, WNOHANG) == pid)
            return exitCodeOf(status);
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ::kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return -1;
}

} // namespace

SimdProcess::SimdProcess(std::vector<std::string> args)
{
    std::vector<std::string> argv = {STARBENCH_SIMD_EXECUTABLE};
    bool has_port = false;
    for (const std::string &a : args)
        has_port = has_port || a == "--port";
    if (!has_port)
        argv.insert(argv.end(), {"--port", "0"});
    argv.insert(argv.end(), args.begin(), args.end());
    const Spawned s = spawn(argv, false);
    pid_ = s.pid;
    out_fd_ = s.out_fd;
    const std::regex serving("serving modbus-tcp on [0-9.]+:([0-9]+)\n");
    const std::regex control("control on [0-9.]+:([0-9]+)\n");
    const auto deadline = SteadyClock::now() + std::chrono::seconds(5);
    std::smatch m;
    while (SteadyClock::now() < deadline && !std::regex_search(output_, m, serving))
        if (!readSome(out_fd_, output_, std::chrono::milliseconds(50)))
            break;
    if (!std::regex_search(output_, m, serving)) {
        stop(SIGKILL);
        throw std::runtime_error("starbench-simd did not start serving:\n" + output_);
    }
    port_ = std::stoi(m[1]);
    if (std::regex_search(output_, m, control))
        control_port_ = std::stoi(m[1]);
    const std::regex serial("serving modbus-rtu [a-z-]+ unit ([0-9]+) on ([^ \n]+)");
    for (auto it = std::sregex_iterator(output_.begin(), output_.end(), serial); it != std::sregex_iterator(); ++it)
        serial_devices_[std::stoi((*it)[1])] = (*it)[2];
}

SimdProcess::~SimdProcess()
{
    if (pid_ > 0)
        stop(SIGTERM);
}

void SimdProcess::kill() { stop(SIGKILL); }

int SimdProcess::stop(int signal_number)
{
    if (pid_ <= 0)
        return -1;
    ::kill(pid_, signal_number);
    const int code = reap(pid_, SteadyClock::now() + std::chrono::seconds(5));
    for (std::size_t before = std::string::npos; before != output_.size();) {
        before = output_.size();
        if (!readSome(out_fd_, output_, std::chrono::milliseconds(0)))
            break;
    }
    ::close(out_fd_);
    pid_ = -1;
    return code;
}

std::string SimdProcess::control(const std::string &line) const
{
    const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(control_port_));
    inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
    if (connect(fd, reinterpret_cast<sockaddr *>(&addr), sizeof addr) != 0) {
        ::close(fd);
        throw std::runtime_error("cannot reach the control port: " + std::string(std::strerror(errno)));
    }
    const std::string request = line + "\n";
    send(fd, request.data(), request.size(), MSG_NOSIGNAL);
    std::string reply;
    const auto deadline = SteadyClock::now() + std::chrono::seconds(5);
    while (reply.find('\n') == std::string::npos && SteadyClock::now() < deadline)
        if (!readSome(fd, reply, std::chrono::milliseconds(50)))
            break;
    ::close(fd);
    return reply.substr(0, reply.find('\n'));
}

hal::modbus::LinkConfig SimdProcess::link(int unit_id) const { return testLink(port_, unit_id); }

hal::modbus::LinkConfig SimdProcess::serialLink(int unit_id) const
{
    const auto found = serial_devices_.find(unit_id);
    if (found == serial_devices_.end())
        throw std::runtime_error("starbench-simd serves no serial line for unit " + std::to_string(unit_id)
                                 + " (started without --rtu?):\n" + output_);
    hal::modbus::LinkConfig c = testLink(0, unit_id);
    c.kind = hal::modbus::LinkKind::Rtu;
    c.serial_device = found->second;
    return c;
}

std::string faultOf(const std::function<void()> &call)
{
    try {
        call();
    } catch (const hal::DeviceFault &e) {
        return e.what();
    }
    return "(no fault)";
}

hal::modbus::LinkConfig testLink(int port, int unit_id)
{
    hal::modbus::LinkConfig c;
    c.address = "127.0.0.1";
    c.port = port;
    c.unit_id = unit_id;
    c.response_timeout = std::chrono::milliseconds(200);
    c.retries = 1;
    c.retry_backoff = std::chrono::milliseconds(10);
    c.reconnect_backoff_min = std::chrono::milliseconds(50);
    c.reconnect_backoff_max = std::chrono::milliseconds(200);
    return c;
}

ProcessResult runProgram(const std::vector<std::string> &argv, const std::string &input,
                         std::chrono::milliseconds timeout)
{
    const Spawned s = spawn(argv, true);
    if (!input.empty())
        (void)!write(s.in_fd, input.data(), input.size());
    ::close(s.in_fd);
    ProcessResult r;
    const auto deadline = SteadyClock::now() + timeout;
    while (SteadyClock::now() < deadline && readSome(s.out_fd, r.output, std::chrono::milliseconds(20))) {
    }
    r.exit_code = reap(s.pid, deadline);
    ::close(s.out_fd);
    return r;
}

ProcessResult runSimd(const std::vector<std::string> &args, std::chrono::milliseconds timeout)
{
    std::vector<std::string> argv = {STARBENCH_SIMD_EXECUTABLE};
    argv.insert(argv.end(), args.begin(), args.end());
    return runProgram(argv, "", timeout);
}

} // namespace starbench::testing_support
