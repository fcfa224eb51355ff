#include "hal/files/bounded_read.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace starbench::files {
namespace {

class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor()
    {
        if (fd_ >= 0)
            ::close(fd_);
    }
    FileDescriptor(const FileDescriptor &) = delete;
    FileDescriptor &operator=(const FileDescriptor &) = delete;
    int get() const { return fd_; }

private:
    int fd_;
};

std::string sizeText(std::size_t bytes)
{
    if (bytes >= (std::size_t(1) << 20) && bytes % (std::size_t(1) << 20) == 0)
        return std::to_string(bytes >> 20) + " MiB";
    return std::to_string(bytes) + " bytes";
}

} // namespace

std::string describeFileType(unsigned mode)
{
    switch (mode & S_IFMT) {
    case S_IFREG: return "a regular file";
    case S_IFDIR: return "a directory";
    case S_IFIFO: return "a FIFO (named pipe)";
    case S_IFCHR: return "a character device";
    case S_IFBLK: return "a block device";
    case S_IFSOCK: return "a socket";
    default: return "not a regular file";
    }
}

std::string readBoundedFile(const std::filesystem::path &path, std::string_view what, std::size_t max_bytes)
{
    const std::string prefix = "cannot read " + std::string(what) + " " + path.string() + ": ";
    // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused just below.
    FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY));
    if (fd.get() < 0)
        throw FileReadError(prefix + std::strerror(errno));
    struct stat status {};
    if (::fstat(fd.get(), &status) != 0)
        throw FileReadError(prefix + std::strerror(errno));
    if (!S_ISREG(status.st_mode))
        throw FileReadError(prefix + "it is " + describeFileType(status.st_mode) + ", not a regular file");
    if (status.st_size < 0 || std::size_t(status.st_size) > max_bytes)
        throw FileReadError(prefix + "it has " + std::to_string(status.st_size) + " bytes, more than the "
                            + sizeText(max_bytes) + " such a file may have");

    std::string content;
    content.resize(std::size_t(status.st_size) + 1);  // one more, to see a file that grew
    std::size_t used = 0;
    for (;;) {
        if (used == content.size()) {
            if (content.size() > max_bytes)
                throw FileReadError(prefix + "it grew past the " + sizeText(max_bytes) + " such a file may have");
            content.resize(std::min(max_bytes + 1, content.size() * 2));
        }
        const ssize_t n = ::read(fd.get(), content.data() + used, content.size() - used);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            throw FileReadError(prefix + std::strerror(errno));
        }
        if (n == 0)
            break;
        used += std::size_t(n);
    }
    if (used > max_bytes)
        throw FileReadError(prefix + "it grew past the " + sizeText(max_bytes) + " such a file may have");
    content.resize(used);
    return content;
}

} // namespace starbench::files
