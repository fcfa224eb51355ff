#include "core/archive/archive_queue.h"

#include "core/session/sha256.h"
#include "hal/files/atomic_write.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace starbench::archive {
namespace fs = std::filesystem;
namespace {

std::int64_t unixNow()
{
    return std::chrono::duration_cast<std::chrono::seconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
}

// One line each; the error's newlines become spaces.
std::string encode(const QueueEntry &e)
{
    std::string error = e.last_error;
    std::replace(error.begin(), error.end(), '\n', ' ');
    return "session=" + e.session_path + "\nattempts=" + std::to_string(e.attempts) +
           "\nnext_attempt_unix=" + std::to_string(e.next_attempt_unix) + "\nlast_error=" + error + "\n";
}

std::optional<QueueEntry> readEntry(const fs::path &file)
{
    std::ifstream in(file);
    if (!in)
        return std::nullopt;
    QueueEntry e;
    e.entry_path = file.string();
    std::string line;
    while (std::getline(in, line)) {
        const std::size_t eq = line.find('=');
        if (eq == std::string::npos)
            continue;
        const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
        if (key == "session")
            e.session_path = value;
        else if (key == "attempts")
            e.attempts = std::atoi(value.c_str());
        else if (key == "next_attempt_unix")
            e.next_attempt_unix = std::atoll(value.c_str());
        else if (key == "last_error")
            e.last_error = value;
    }
    if (e.session_path.empty())
        return std::nullopt;
    return e;
}

} // namespace

std::int64_t backoffSeconds(int attempts)
{
    if (attempts <= 0)
        return 0;
    const int doublings = std::min(attempts - 1, 7);
    return std::min<std::int64_t>(30LL << doublings, 3600);
}

ArchiveQueue::ArchiveQueue(std::string folder) : folder_(std::move(folder))
{
    fs::create_directories(folder_);
}

std::optional<std::string> ArchiveQueue::configuredFolder()
{
    const char *value = std::getenv("STARBENCH_ARCHIVE_QUEUE");
    if (value == nullptr || *value == '\0')
        return std::nullopt;
    return std::string(value);
}

QueueEntry ArchiveQueue::enqueue(const std::string &session_path)
{
    QueueEntry e;
    e.session_path = fs::absolute(session_path).lexically_normal().string();
    Sha256 name;
    name.add(e.session_path);
    e.entry_path = (fs::path(folder_) / (name.finishHex().substr(0, 24) + ".queued")).string();
    if (const std::optional<QueueEntry> held = readEntry(e.entry_path))
        return *held;
    write(e);
    return e;
}

std::vector<QueueEntry> ArchiveQueue::entries() const
{
    std::vector<QueueEntry> out;
    for (const fs::directory_entry &f : fs::directory_iterator(folder_)) {
        if (f.path().extension() != ".queued")
            continue;
        if (std::optional<QueueEntry> e = readEntry(f.path()))
            out.push_back(std::move(*e));
    }
    std::sort(out.begin(), out.end(),
              [](const QueueEntry &a, const QueueEntry &b) { return a.session_path < b.session_path; });
    return out;
}

void ArchiveQueue::remove(const QueueEntry &entry)
{
    fs::remove(entry.entry_path);
}

void ArchiveQueue::recordFailure(QueueEntry &entry, const std::string &error, std::int64_t now_unix)
{
    ++entry.attempts;
    entry.last_error = error;
    entry.next_attempt_unix = (now_unix != 0 ? now_unix : unixNow()) + backoffSeconds(entry.attempts);
    write(entry);
}

void ArchiveQueue::write(const QueueEntry &entry)
{
    files::AtomicFileWriter out(entry.entry_path);
    out.write(encode(entry));
    out.commit();
}

std::vector<SyncItem> syncQueue(ArchiveQueue &queue,
                                const std::function<std::unique_ptr<Connection>()> &connect,
                                const SyncOptions &options)
{
    const std::int64_t now = options.now_unix != 0 ? options.now_unix : unixNow();
    std::vector<SyncItem> items;
    std::unique_ptr<Connection> connection;
    std::string connect_error;
    for (QueueEntry &entry : queue.entries()) {
        SyncItem item;
        item.entry = entry;
        if (!options.ignore_backoff && entry.next_attempt_unix > now) {
            item.waiting = true;
            items.push_back(std::move(item));
            continue;
        }
        try {
            if (!connection && connect_error.empty()) {
                try {
                    connection = connect();
                } catch (const std::exception &e) {
                    connect_error = e.what();
                }
            }
            if (!connection)
                throw ArchiveError(connect_error);
            item.result = pushSession(*connection, entry.session_path, options.push);
            item.pushed = true;
            queue.remove(entry);
        } catch (const std::exception &e) {
            item.error = e.what();
            queue.recordFailure(item.entry, item.error, now);
            // A broken link serves no more pushes; the next entry connects again.
            if (!dynamic_cast<const ArchiveError *>(&e) ||
                static_cast<const ArchiveError &>(e).sqlstate().empty())
                connection.reset();
        }
        items.push_back(std::move(item));
    }
    return items;
}

} // namespace starbench::archive
