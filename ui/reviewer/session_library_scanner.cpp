#include "ui/reviewer/session_library_scanner.h"

#include "ui/reviewer/session_library_model.h"

#include <QDir>
#include <QDirIterator>
#include <QtConcurrent/QtConcurrentMap>

namespace starbench::ui {

SessionLibraryScanner::SessionLibraryScanner(SessionLibraryModel &model, QObject *parent) : QObject(parent), model_(model)
{
    connect(&watcher_, &QFutureWatcher<SessionSummary>::resultReadyAt, this, &SessionLibraryScanner::onResultReady);
    connect(&watcher_, &QFutureWatcher<SessionSummary>::progressValueChanged, this,
            [this](int value) { emit progress(value, watcher_.progressMaximum()); });
    connect(&watcher_, &QFutureWatcher<SessionSummary>::finished, this, &SessionLibraryScanner::finished);
}

SessionLibraryScanner::~SessionLibraryScanner()
{
    // The files still queued are dropped; the ones being opened finish before we go.
    watcher_.cancel();
    watcher_.waitForFinished();
}

QStringList SessionLibraryScanner::sessionFilesIn(const QString &folder)
{
    // The wizards file sessions under {model}/{serial}/ (ui/wizard/unit_folders.h): the
    // folder's whole tree is the library.
    QStringList files;
    QDirIterator it(folder, {QStringLiteral("*.starbench")}, QDir::Files | QDir::Readable, QDirIterator::Subdirectories);
    while (it.hasNext())
        files.push_back(it.next());
    files.sort();
    return files;
}

void SessionLibraryScanner::start(const QString &folder)
{
    cancel();
    watcher_.waitForFinished();
    model_.clear();
    cancelled_ = false;
    if (!QDir(folder).exists()) {
        emit scanFailed(tr("The sessions folder %1 does not exist.").arg(folder));
        emit finished();
        return;
    }
    const QStringList files = sessionFilesIn(folder);
    emit progress(0, static_cast<int>(files.size()));
    watcher_.setFuture(QtConcurrent::mapped(files, &summariseSessionFile));
}

void SessionLibraryScanner::cancel()
{
    if (watcher_.isRunning()) {
        cancelled_ = true;
        watcher_.cancel();
    }
}

bool SessionLibraryScanner::isRunning() const
{
    return watcher_.isRunning();
}

void SessionLibraryScanner::onResultReady(int index)
{
    model_.addOrReplace(watcher_.resultAt(index));
}

} // namespace starbench::ui
