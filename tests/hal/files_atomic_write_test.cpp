#include "files_fixture.h"
#include "hal/files/atomic_write.h"
#include "support/small_filesystem.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

namespace starbench::files {
namespace {

using Names = std::vector<std::string>;

std::string writeError(const std::filesystem::path &path, const std::string &bytes)
{
    try {
        writeFileAtomically(path, bytes);
    } catch (const FileWriteError &e) {
        return e.what();
    }
    ADD_FAILURE() << "no error writing " << path;
    return {};
}

// Files may grow to `bytes` only while it lives (SIGXFSZ ignored, so a write past the
// limit fails with EFBIG instead of ending the process): a disk that fills mid-file.
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes)
    {
        ::getrlimit(RLIMIT_FSIZE, &saved_);
        previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{bytes, saved_.rlim_max};
        ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    ~FileSizeLimit()
    {
        ::setrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, previous_handler_);
    }

private:
    rlimit saved_{};
    void (*previous_handler_)(int) = nullptr;
};

TEST(AtomicWrite, writesTheWholeFileAndLeavesNothingElse)
{
    Folder folder;
    const std::string bytes(300000, 'r');  // more than the writer's buffer
    writeFileAtomically(folder.file("report.html"), bytes);
    EXPECT_EQ(contentOf(folder.file("report.html")), bytes);
    EXPECT_EQ(folder.names(), Names{"report.html"});
}

TEST(AtomicWrite, replacesAnExistingFileKeepingItsPermissions)
{
    Folder folder;
    writeFileAtomically(folder.file("a.csv"), "old\n");
    ::chmod(folder.file("a.csv").c_str(), 0640);
    AtomicFileWriter writer(folder.file("a.csv"));
    writer.write("new,");
    writer.write("rows\n");
    EXPECT_EQ(contentOf(folder.file("a.csv")), "old\n");  // untouched until commit
    writer.commit();
    EXPECT_EQ(contentOf(folder.file("a.csv")), "new,rows\n");
    struct stat status {};
    ::stat(folder.file("a.csv").c_str(), &status);
    EXPECT_EQ(status.st_mode & 0777, 0640u);
    EXPECT_EQ(folder.names(), Names{"a.csv"});
}

TEST(AtomicWrite, aWriterNotCommittedLeavesTheOldFileAndNoTemporary)
{
    Folder folder;
    writeFileAtomically(folder.file("a.csv"), "good\n");
    {
        AtomicFileWriter writer(folder.file("a.csv"));
        writer.write(std::string(200000, 'x'));
    }
    EXPECT_EQ(contentOf(folder.file("a.csv")), "good\n");
    EXPECT_EQ(folder.names(), Names{"a.csv"});
}

// /dev/full's device number on a node of the test's own, so that a writer that replaced
// its target with a file (as renaming onto it would) harms only that node.
TEST(AtomicWrite, aFullDeviceFailsWithTheSystemsReasonAndStaysADevice)
{
    Folder folder;
    const std::filesystem::path full = folder.file("full");
    if (::mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)) != 0)
        GTEST_SKIP() << "cannot make a /dev/full node: " << std::strerror(errno) << " (needs root, as CI has)";
    const std::string message = writeError(full, "some bytes");
    EXPECT_NE(message.find("cannot write " + full.string() + ": No space left on device"), std::string::npos)
        << message;
    std::filesystem::create_symlink(full, folder.file("link.pdf"));
    EXPECT_NE(writeError(folder.file("link.pdf"), "x").find("No space left on device"), std::string::npos);
    struct stat status {};
    ASSERT_EQ(::stat(full.c_str(), &status), 0);
    EXPECT_TRUE(S_ISCHR(status.st_mode)) << "the device must never be replaced by a file";
    EXPECT_EQ(folder.names(), (Names{"full", "link.pdf"}));
}

TEST(AtomicWrite, aDiskThatFillsMidFileKeepsTheOldFileWhole)
{
    Folder folder;
    writeFileAtomically(folder.file("results.json"), "{\"good\": true}\n");
    std::string message;
    {
        const FileSizeLimit limit(100 * 1024);
        message = writeError(folder.file("results.json"), std::string(750 * 1024, 'p'));
    }
    EXPECT_NE(message.find("File too large"), std::string::npos) << message;
    EXPECT_EQ(contentOf(folder.file("results.json")), "{\"good\": true}\n");
    EXPECT_EQ(folder.names(), Names{"results.json"});
}

TEST(AtomicWrite, aFullFilesystemFailsAndLeavesNoPartialFile)
{
    const testing_support::SmallFilesystem small(64 * 1024);
    if (!small.ok())
        GTEST_SKIP() << small.reason();
    const std::filesystem::path target = small.path() / "report.pdf";
    const std::string message = writeError(target, std::string(750 * 1024, 'p'));
    EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
    EXPECT_FALSE(std::filesystem::exists(target));
    EXPECT_TRUE(std::filesystem::is_empty(small.path())) << "the temporary file was left behind";
}

TEST(AtomicWrite, aMissingFolderIsNamed)
{
    Folder folder;
    const std::string message = writeError(folder.file("no/such/folder/x.csv"), "x");
    EXPECT_NE(message.find("x.csv"), std::string::npos) << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
}

TEST(AtomicWrite, aFolderAsTheTargetIsRefusedAndKept)
{
    Folder folder;
    std::filesystem::create_directory(folder.file("out"));
    EXPECT_NE(writeError(folder.file("out"), "x").find("a directory"), std::string::npos);
    EXPECT_TRUE(std::filesystem::is_directory(folder.file("out")));
}

TEST(AtomicWrite, aSymbolicLinkIsWrittenThrough)
{
    Folder folder;
    writeFileAtomically(folder.file("real.csv"), "old");
    std::filesystem::create_symlink(folder.file("real.csv"), folder.file("link.csv"));
    writeFileAtomically(folder.file("link.csv"), "new");
    EXPECT_TRUE(std::filesystem::is_symlink(folder.file("link.csv")));
    EXPECT_EQ(contentOf(folder.file("real.csv")), "new");
}

} // namespace
} // namespace starbench::files
