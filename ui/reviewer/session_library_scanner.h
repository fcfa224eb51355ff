#pragma once

#include "ui/reviewer/session_summary.h"

#include <QFutureWatcher>
#include <QObject>
#include <QStringList>

namespace starbench::ui {

class SessionLibraryModel;

// Scans a folder's .starbench files into a SessionLibraryModel on the thread pool (each
// file is opened read-only and its digest verified, which takes a while for a long
// campaign). Lives on the UI thread: start() returns at once, rows arrive in the model as
// each file is done, progress() counts them and finished() says when all are in or the
// scan was cancelled. A new start() cancels the scan in progress.
class SessionLibraryScanner : public QObject {
    Q_OBJECT
public:
    explicit SessionLibraryScanner(SessionLibraryModel &model, QObject *parent = nullptr);
    ~SessionLibraryScanner() override;

    // The .starbench files in `folder` and its subfolders, by path.
    static QStringList sessionFilesIn(const QString &folder);

    // Clears the model and scans `folder`. A folder that does not exist is an error
    // (scanFailed), not a crash.
    void start(const QString &folder);
    void cancel();
    bool isRunning() const;
    bool wasCancelled() const { return cancelled_; }

signals:
    void progress(int done, int total);
    void finished();
    void scanFailed(const QString &message);

private:
    void onResultReady(int index);

    SessionLibraryModel &model_;
    QFutureWatcher<SessionSummary> watcher_;
    bool cancelled_ = false;
};

} // namespace starbench::ui
