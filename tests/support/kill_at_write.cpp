// Preloaded (LD_PRELOAD) into a starbench child by the kill-at-every-write test. It counts
// the process's positioned file writes (pwrite, pwrite64: every write SQLite makes to a
// session, its log or journal, and the commit record beside it) across all threads, in
// the order they happen, and
//   STARBENCH_KILL_AT_WRITE=N       kills the process with SIGKILL just before write N (1..);
//   STARBENCH_WRITE_COUNT_FILE=PATH writes the number of writes made to PATH at exit.
// strace's inject=pwrite64:signal=KILL:when=N counts per thread ("per tracee"), so with the
// recording thread and the main thread both writing it cannot name the Nth write of the
// process.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <sys/types.h>
#include <unistd.h>

namespace {

std::atomic<long> g_writes{0};

long killAt()
{
    static const long n = [] {
        const char *text = std::getenv("STARBENCH_KILL_AT_WRITE");
        return text != nullptr ? std::atol(text) : -1L;
    }();
    return n;
}

void countWrite()
{
    if (g_writes.fetch_add(1) + 1 == killAt())
        raise(SIGKILL);
}

using PwriteFn = ssize_t (*)(int, const void *, size_t, off_t);

PwriteFn next(const char *name)
{
    return reinterpret_cast<PwriteFn>(dlsym(RTLD_NEXT, name));
}

struct CountReport {
    ~CountReport()
    {
        const char *path = std::getenv("STARBENCH_WRITE_COUNT_FILE");
        if (path == nullptr)
            return;
        if (std::FILE *out = std::fopen(path, "w")) {
            std::fprintf(out, "%ld\n", g_writes.load());
            std::fclose(out);
        }
    }
} g_report;

} // namespace

extern "C" ssize_t pwrite64(int fd, const void *buf, size_t count, off_t offset)
{
    static const PwriteFn real = next("pwrite64");
    countWrite();
    return real(fd, buf, count, offset);
}

extern "C" ssize_t pwrite(int fd, const void *buf, size_t count, off_t offset)
{
    static const PwriteFn real = next("pwrite");
    countWrite();
    return real(fd, buf, count, offset);
}
