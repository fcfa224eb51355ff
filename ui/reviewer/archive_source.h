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

    const archive::Trend &lastTrend() const { return trend_; }
    const std::vector<archive::ArchivedSessionSummary> &lastHistory() const { return history_; }

    void refresh(const archive::SessionFilter &filter = {});
    void fetch(const QString &session_uuid);
    // The trend of one figure (archive::trend with its control limits), then trendRead.
    void readTrend(const QString &quantity, const archive::SessionFilter &filter = {});
    // Every session of a unit's serial, across its firmware versions, then historyRead.
    void readHistory(const QString &serial);

signals:
    void listed();
    void listFailed(const QString &message);
    void fetched(const QString &uuid, const QString &path);
    void fetchFailed(const QString &uuid, const QString &message);
    void trendRead();
    void trendFailed(const QString &message);
    void historyRead(const QString &serial);
    void historyFailed(const QString &serial, const QString &message);

private:
    QString cache_folder_;
    archive::ArchiveTarget target_;
    std::vector<archive::ArchivedSessionSummary> sessions_;
    archive::Trend trend_;
    std::vector<archive::ArchivedSessionSummary> history_;
    int list_generation_ = 0;
    int fetch_generation_ = 0;
    int trend_generation_ = 0;
    int history_generation_ = 0;
};

} // namespace starbench::ui
