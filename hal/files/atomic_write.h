#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace starbench::files {

// An output file that could not be written: what() is "cannot write <path>: <the OS's
// reason>" (e.g. "No space left on device").
class FileWriteError : public std::runtime_error {
public:
    FileWriteError(const std::filesystem::path &path, const std::string &reason)
        : std::runtime_error("cannot write " + path.string() + ": " + reason), reason_(reason)
    {
    }
    const std::string &reason() const { return reason_; }  // without the path

private:
    std::string reason_;
};

// Writes an output file whole or not at all. The bytes go to a temporary file in the
// target's folder, which is flushed, fsynced, closed (each step checked) and then renamed
// onto the target, so a reader sees the old file or the complete new one; on any error the
// temporary is removed and an existing target is left as it was. A symbolic link is
// written through (its target is replaced). An existing FIFO or character device
// (/dev/stdout, a pipe) is written directly, every write checked. The new file's
// permissions are those of the file it replaces, or 0666 less the umask.
class AtomicFileWriter {
public:
    explicit AtomicFileWriter(const std::filesystem::path &target);  // throws FileWriteError
    ~AtomicFileWriter();  // removes the temporary unless committed
    AtomicFileWriter(const AtomicFileWriter &) = delete;
    AtomicFileWriter &operator=(const AtomicFileWriter &) = delete;

    void write(std::string_view bytes);  // throws FileWriteError
    void commit();                       // throws FileWriteError; the target is complete after it

    const std::filesystem::path &target() const { return target_; }

private:
    void flushBuffer();
    void writeAll(std::string_view bytes);
    [[noreturn]] void fail(const std::string &reason);
    void discard() noexcept;

    std::filesystem::path target_;     // as given, for messages
    std::filesystem::path final_path_; // the file renamed onto (a link's target)
    std::filesystem::path temporary_;  // empty when writing directly
    std::string buffer_;
    int fd_ = -1;
    bool committed_ = false;
};

// One AtomicFileWriter: write(bytes), commit().
void writeFileAtomically(const std::filesystem::path &target, std::string_view bytes);

} // namespace starbench::files
