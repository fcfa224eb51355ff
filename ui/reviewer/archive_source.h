#pragma once

#include "core/archive/archive_connection.h"
#include "core/archive/archive_read.h"

#include <QObject>
#include <QString>
#include <vector>

namespace starbench::ui {

// The reviewer's Archive source: the archived sessions (from the read service,
// docs/ARCHIVE.md) and, for one of them, a file to open exactly as a session file.
// An archived session is written once into the cache folder (`archive pull`) and the
// reviewer opens that copy read-only, verifying it as any file.
// Lives on the UI thread; every query and pull runs on the thread pool, on a connection
// of its own, and comes back as a signal. A request supersedes an unfinished one of its kind.
class ArchiveSource : public QObject {
    Q_OBJECT
public:
    // `target`: where to read (default: the read service of the environment).
    ArchiveSource(const QString &cache_folder, archive::ArchiveTarget target, QObject *parent = nullptr);
    ~ArchiveSource() override;

    const QString &cacheFolder() const { return cache_folder_; }
    const std::vector<archive::ArchivedSessionSummary> &sessions() const { return sessions_; }

    void refresh(const archive::SessionFilter &filter = {});
    void fetch(const QString &session_uuid);

signals:
    void listed();
    void listFailed(const QString &message);
    void fetched(const QString &uuid, const QString &path);
    void fetchFailed(const QString &uuid, const QString &message);

private:
    QString cache_folder_;
    archive::ArchiveTarget target_;
    std::vector<archive::ArchivedSessionSummary> sessions_;
    int list_generation_ = 0;
    int fetch_generation_ = 0;
};

} // namespace starbench::ui
