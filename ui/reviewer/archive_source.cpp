#include "ui/reviewer/archive_source.h"

#include "core/archive/archive_digest.h"

#include <memory>
#include <QDir>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QtConcurrent>

namespace starbench::ui {
namespace {

struct Listing {
    std::vector<archive::ArchivedSessionSummary> sessions;
    QString error;
};

struct TrendRead {
    archive::Trend trend;
    QString error;
};

struct Fetch {
    QString path;
    QString error;
};

// Runs `work` on the pool and hands its result to `done` on the receiver's thread.
template <typename T, typename Work, typename Done> void runInPool(QObject *receiver, Work work, Done done)
{
    auto *watcher = new QFutureWatcher<T>(receiver);
    QObject::connect(watcher, &QFutureWatcher<T>::finished, receiver, [watcher, done] {
        done(watcher->result());
        watcher->deleteLater();
    });
    watcher->setFuture(QtConcurrent::run(work));
}

} // namespace

ArchiveSource::ArchiveSource(const QString &cache_folder, archive::ArchiveTarget target, QObject *parent)
    : QObject(parent), cache_folder_(cache_folder), target_(std::move(target))
{
}

ArchiveSource::~ArchiveSource() = default;

void ArchiveSource::refresh(const archive::SessionFilter &filter)
{
    const int generation = ++list_generation_;
    const archive::ArchiveTarget target = target_;
    runInPool<Listing>(
        this,
        [target, filter] {
            Listing out;
            try {
                archive::Connection connection(target);
                out.sessions = archive::listSessions(connection, filter);
            } catch (const std::exception &e) {
                out.error = QString::fromUtf8(e.what());
            }
            return out;
        },
        [this, generation](const Listing &out) {
            if (generation != list_generation_)
                return; // a later refresh is on its way
            if (!out.error.isEmpty()) {
                emit listFailed(out.error);
                return;
            }
            sessions_ = out.sessions;
            emit listed();
        });
}

void ArchiveSource::fetch(const QString &session_uuid)
{
    const int generation = ++fetch_generation_;
    const archive::ArchiveTarget target = target_;
    const QString path = QDir(cache_folder_).filePath(session_uuid + QStringLiteral(".starbench"));
    const QString folder = cache_folder_;
    runInPool<Fetch>(
        this,
        [target, session_uuid, path, folder] {
            Fetch out;
            out.path = path;
            try {
                // An archived session never changes: a copy pulled before is the same
                // session (and is verified when it is opened, as any file).
                if (!QFileInfo::exists(path)) {
                    QDir().mkpath(folder);
                    archive::Connection connection(target);
                    archive::pullSession(connection, session_uuid.toStdString(), path.toStdString());
                }
            } catch (const std::exception &e) {
                out.error = QString::fromUtf8(e.what());
            }
            return out;
        },
        [this, generation, session_uuid](const Fetch &out) {
            if (generation != fetch_generation_)
                return;
            if (!out.error.isEmpty())
                emit fetchFailed(session_uuid, out.error);
            else
                emit fetched(session_uuid, out.path);
        });
}

void ArchiveSource::readTrend(const QString &quantity, const archive::SessionFilter &filter)
{
    const int generation = ++trend_generation_;
    const archive::ArchiveTarget target = target_;
    const std::string name = quantity.trimmed().toStdString();
    runInPool<TrendRead>(
        this,
        [target, name, filter] {
            TrendRead out;
            try {
                archive::Connection connection(target);
                out.trend = archive::trend(connection, name, filter);
            } catch (const std::exception &e) {
                out.error = QString::fromUtf8(e.what());
            }
            return out;
        },
        [this, generation](const TrendRead &out) {
            if (generation != trend_generation_)
                return;
            if (!out.error.isEmpty()) {
                emit trendFailed(out.error);
                return;
            }
            trend_ = out.trend;
            emit trendRead();
        });
}

void ArchiveSource::readHistory(const QString &serial)
{
    const int generation = ++history_generation_;
    const archive::ArchiveTarget target = target_;
    archive::SessionFilter filter;
    filter.serial = serial.trimmed().toStdString();
    runInPool<Listing>(
        this,
        [target, filter] {
            Listing out;
            try {
                archive::Connection connection(target);
                out.sessions = archive::listSessions(connection, filter);
            } catch (const std::exception &e) {
                out.error = QString::fromUtf8(e.what());
            }
            return out;
        },
        [this, generation, serial](const Listing &out) {
            if (generation != history_generation_)
                return;
            if (!out.error.isEmpty()) {
                emit historyFailed(serial, out.error);
                return;
            }
            history_ = out.sessions;
            emit historyRead(serial);
        });
}

} // namespace starbench::ui
