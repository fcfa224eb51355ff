#pragma once

// A small filesystem of its own for the tests of full-disk behaviour: a tmpfs of a few
// kilobytes mounted on a fresh folder (needs root, as CI runs; elsewhere ok() is false and
// reason() says why, for GTEST_SKIP / QSKIP), unmounted and removed when it goes.
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <sys/mount.h>

namespace starbench::testing_support {

class SmallFilesystem {
public:
    explicit SmallFilesystem(std::size_t bytes)
    {
        std::random_device random;
        path_ = std::filesystem::temp_directory_path()
                / ("starbench-small-fs-" + std::to_string(random()) + "-" + std::to_string(random()));
        std::filesystem::create_directories(path_);
        const std::string options = "size=" + std::to_string(bytes) + ",mode=0777";
        if (::mount("tmpfs", path_.c_str(), "tmpfs", MS_NOSUID | MS_NODEV, options.c_str()) == 0)
            mounted_ = true;
        else
            reason_ = "cannot mount a tmpfs to fill (" + std::string(std::strerror(errno))
                      + "); this test needs root with CAP_SYS_ADMIN, as CI has";
    }
    ~SmallFilesystem()
    {
        if (mounted_)
            ::umount2(path_.c_str(), MNT_DETACH);
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    SmallFilesystem(const SmallFilesystem &) = delete;
    SmallFilesystem &operator=(const SmallFilesystem &) = delete;

    bool ok() const { return mounted_; }
    const std::string &reason() const { return reason_; }
    const std::filesystem::path &path() const { return path_; }

private:
    std::filesystem::path path_;
    bool mounted_ = false;
    std::string reason_;
};

} // namespace starbench::testing_support
