#include "files_fixture.h"
#include "hal/files/bounded_read.h"

#include <chrono>
#include <fstream>
#include <gtest/gtest.h>
#include <sys/stat.h>

namespace starbench::files {
namespace {

std::string messageOf(const std::filesystem::path &path, std::size_t max_bytes = kMaxConfigFileBytes)
{
    try {
        readBoundedFile(path, "profile file", max_bytes);
    } catch (const FileReadError &e) {
        return e.what();
    }
    ADD_FAILURE() << "no error for " << path;
    return {};
}

TEST(BoundedRead, readsARegularFileWhole)
{
    Folder folder;
    const std::string content = std::string("{\"a\": 1}\n") + std::string(100000, ' ');
    std::ofstream(folder.file("p.json"), std::ios::binary) << content;
    EXPECT_EQ(readBoundedFile(folder.file("p.json"), "profile file"), content);
}

TEST(BoundedRead, anEmptyFileIsEmpty)
{
    Folder folder;
    std::ofstream(folder.file("e.json")).close();
    EXPECT_EQ(readBoundedFile(folder.file("e.json"), "profile file"), "");
}

TEST(BoundedRead, aCharacterDeviceIsRefusedAtOnceWithoutReading)
{
    const auto start = std::chrono::steady_clock::now();
    const std::string message = messageOf("/dev/zero");
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
    EXPECT_NE(message.find("cannot read profile file /dev/zero"), std::string::npos) << message;
    EXPECT_NE(message.find("a character device, not a regular file"), std::string::npos) << message;
}

TEST(BoundedRead, aFifoIsRefusedWithoutWaitingForAWriter)
{
    Folder folder;
    ASSERT_EQ(::mkfifo(folder.file("pipe").c_str(), 0600), 0);
    const std::string message = messageOf(folder.file("pipe"));
    EXPECT_NE(message.find("a FIFO (named pipe), not a regular file"), std::string::npos) << message;
}

TEST(BoundedRead, aDirectoryIsRefused)
{
    Folder folder;
    std::filesystem::create_directory(folder.file("sub"));
    EXPECT_NE(messageOf(folder.file("sub")).find("a directory"), std::string::npos);
}

TEST(BoundedRead, aFileOverTheLimitIsRefusedNamingBothSizes)
{
    Folder folder;
    std::ofstream(folder.file("big.json"), std::ios::binary) << std::string(1025, 'x');
    const std::string message = messageOf(folder.file("big.json"), 1024);
    EXPECT_NE(message.find("1025 bytes"), std::string::npos) << message;
    EXPECT_NE(message.find("1024 bytes"), std::string::npos) << message;
    std::filesystem::resize_file(folder.file("big.json"), 1024);
    EXPECT_EQ(readBoundedFile(folder.file("big.json"), "profile file", 1024).size(), 1024u);
}

TEST(BoundedRead, theDefaultLimitIsSixteenMebibytes)
{
    Folder folder;
    std::ofstream(folder.file("huge.json")).close();
    std::filesystem::resize_file(folder.file("huge.json"), kMaxConfigFileBytes + 1);  // sparse
    const std::string message = messageOf(folder.file("huge.json"));
    EXPECT_NE(message.find("more than the 16 MiB"), std::string::npos) << message;
}

TEST(BoundedRead, aMissingFileGivesTheSystemsReason)
{
    Folder folder;
    const std::string message = messageOf(folder.file("nothere.json"));
    EXPECT_NE(message.find("nothere.json: No such file or directory"), std::string::npos) << message;
}

} // namespace
} // namespace starbench::files
