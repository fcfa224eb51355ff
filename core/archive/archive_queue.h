#pragma once

#include "core/archive/archive_connection.h"
#include "core/archive/archive_push.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace starbench::archive {

// A session waiting for the archive: one small file in the queue folder, named after the
// session file's absolute path, rewritten whole (temporary + rename) at each attempt.
struct QueueEntry {
    std::string entry_path;             // the entry's own file
    std::string session_path;           // the .starbench file, absolute
    int attempts = 0;                   // failed uploads so far
    std::int64_t next_attempt_unix = 0; // not tried again before (the back-off)
    std::string last_error;
};

// The wait after `attempts` failures: 30 s, doubling, at most an hour.
std::int64_t backoffSeconds(int attempts);

// The folder of sessions waiting for the archive. Every method may be called from any
// process; an entry is removed only once its session is in the archive.
class ArchiveQueue {
public:
    explicit ArchiveQueue(std::string folder);
    // STARBENCH_ARCHIVE_QUEUE, when set: where `starbench run` queues what it closes.
    static std::optional<std::string> configuredFolder();

    const std::string &folder() const { return folder_; }
    // Queues a closed session (again: a no-op that keeps its attempts).
    QueueEntry enqueue(const std::string &session_path);
    std::vector<QueueEntry> entries() const; // by session path
    void remove(const QueueEntry &entry);
    void recordFailure(QueueEntry &entry, const std::string &error, std::int64_t now_unix);

private:
    void write(const QueueEntry &entry);
    std::string folder_;
};

struct SyncOptions {
    bool ignore_backoff = false; // `sync --now`: try every entry, due or not
    std::int64_t now_unix = 0;   // 0: the clock's
    PushOptions push;
};

struct SyncItem {
    QueueEntry entry; // as it is after the attempt (a failure counted)
    bool pushed = false;
    bool waiting = false; // not due yet
    PushResult result;    // when pushed
    std::string error;    // when it failed this time
};

// Pushes every due entry, removing each one the archive then holds; a failure keeps the
// entry with its attempts counted and its next attempt backed off. `connect` is called once,
// when the first due entry is reached; if it fails, every due entry counts the failure.
std::vector<SyncItem> syncQueue(ArchiveQueue &queue,
                                const std::function<std::unique_ptr<Connection>()> &connect,
                                const SyncOptions &options = {});

} // namespace starbench::archive
