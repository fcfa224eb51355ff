#include "hal/files/atomic_write.h"

#include "hal/files/bounded_read.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace starbench::files {
namespace {

constexpr std::size_t kBufferBytes = 64 * 1024;

std::string osReason(int error) { return std::strerror(error); }

// A fresh name in the target's folder: ".<name>.<random>.part".
std::filesystem::path temporaryName(const std::filesystem::path &folder, const std::filesystem::path &final_path)
{
    static thread_local std::mt19937_64 generator{std::random_device{}()};
    char suffix[17];
    std::snprintf(suffix, sizeof suffix, "%016llx", static_cast<unsigned long long>(generator()));
    return folder / ("." + final_path.filename().string() + "." + suffix + ".part");
}

} // namespace

AtomicFileWriter::AtomicFileWriter(const std::filesystem::path &target) : target_(target)
{
    if (target.empty())
        throw FileWriteError(target, "an output file needs a name");
    std::error_code ec;
    final_path_ = std::filesystem::is_symlink(target, ec) ? std::filesystem::weakly_canonical(target, ec) : target;
    if (ec || final_path_.empty())
        final_path_ = target;
    if (final_path_.filename().empty())
        throw FileWriteError(target, "it names a folder, not a file");

    struct stat existing {};
    const bool exists = ::stat(final_path_.c_str(), &existing) == 0;
    if (exists && (S_ISCHR(existing.st_mode) || S_ISFIFO(existing.st_mode))) {
        fd_ = ::open(final_path_.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
        if (fd_ < 0)
            fail(osReason(errno));
        return;
    }
    if (exists && !S_ISREG(existing.st_mode))
        throw FileWriteError(target, "it is " + describeFileType(existing.st_mode));

    const std::filesystem::path folder = final_path_.has_parent_path() ? final_path_.parent_path() : ".";
    for (int attempt = 0; attempt < 100 && fd_ < 0; ++attempt) {
        temporary_ = temporaryName(folder, final_path_);
        fd_ = ::open(temporary_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd_ < 0 && errno != EEXIST) {
            const int error = errno;
            temporary_.clear();
            throw FileWriteError(target, "cannot create a file in " + folder.string() + ": " + osReason(error));
        }
    }
    if (fd_ < 0) {
        temporary_.clear();
        throw FileWriteError(target, "no free temporary name in " + folder.string());
    }
    if (exists && ::fchmod(fd_, existing.st_mode & 07777) != 0)
        fail(osReason(errno));
    buffer_.reserve(kBufferBytes);
}

AtomicFileWriter::~AtomicFileWriter()
{
    if (!committed_)
        discard();
}

void AtomicFileWriter::write(std::string_view bytes)
{
    if (fd_ < 0)
        fail("the file is already closed");
    if (buffer_.size() + bytes.size() > kBufferBytes)
        flushBuffer();
    if (bytes.size() >= kBufferBytes)
        writeAll(bytes);  // large pieces go straight to the file
    else
        buffer_.append(bytes);
}

void AtomicFileWriter::flushBuffer()
{
    writeAll(buffer_);
    buffer_.clear();
}

void AtomicFileWriter::writeAll(std::string_view bytes)
{
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            fail(osReason(errno));
        }
        if (n == 0)
            fail("the file system took no more bytes");
        done += std::size_t(n);
    }
}

void AtomicFileWriter::commit()
{
    if (committed_ || fd_ < 0)
        fail("the file is already closed");
    flushBuffer();
    if (temporary_.empty()) {  // a pipe or a device: nothing to sync or rename
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0)
            fail(osReason(errno));
        committed_ = true;
        return;
    }
    if (::fsync(fd_) != 0)
        fail(osReason(errno));
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0)
        fail(osReason(errno));
    if (::rename(temporary_.c_str(), final_path_.c_str()) != 0)
        fail(osReason(errno));
    temporary_.clear();
    committed_ = true;
    // The rename itself reaches the disk with the folder's entry; a failure here leaves a
    // complete file in place, so it is not an error.
    const std::filesystem::path folder = final_path_.has_parent_path() ? final_path_.parent_path() : ".";
    const int folder_fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (folder_fd >= 0) {
        ::fsync(folder_fd);
        ::close(folder_fd);
    }
}

void AtomicFileWriter::fail(const std::string &reason)
{
    discard();
    throw FileWriteError(target_, reason);
}

void AtomicFileWriter::discard() noexcept
{
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
    if (!temporary_.empty()) {
        ::unlink(temporary_.c_str());
        temporary_.clear();
    }
    buffer_.clear();
}

void writeFileAtomically(const std::filesystem::path &target, std::string_view bytes)
{
    AtomicFileWriter writer(target);
    writer.write(bytes);
    writer.commit();
}

} // namespace starbench::files
