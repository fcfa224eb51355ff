#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace starbench::files {

// The largest configuration file read (profiles, bench files, register maps, replay
// sidecars): far above any real one, small enough that a wrong path costs nothing.
inline constexpr std::size_t kMaxConfigFileBytes = std::size_t(16) << 20;  // 16 MiB

// A file that could not be read: what() is "cannot read <what> <path>: <reason>".
class FileReadError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The whole content of a regular file of at most max_bytes. Refuses, without blocking or
// reading them, FIFOs, devices (/dev/zero), sockets and directories, and refuses a file
// larger than max_bytes (also one that grows past it while being read). `what` names the
// file's role in the message ("profile file", "bench configuration").
std::string readBoundedFile(const std::filesystem::path &path, std::string_view what,
                            std::size_t max_bytes = kMaxConfigFileBytes);

// "a FIFO", "a character device", ... for a st_mode that is not a regular file.
std::string describeFileType(unsigned mode);

} // namespace starbench::files
