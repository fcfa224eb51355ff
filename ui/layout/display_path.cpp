#include "ui/layout/display_path.h"

#include <QAbstractButton>
#include <QAbstractItemModel>
#include <QAbstractItemView>
#include <QDir>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QStatusBar>
#include <QTabWidget>
#include <QTextEdit>
#include <QWidget>

namespace starbench::ui {
namespace {

bool holdsMachinePath(const QString &text)
{
    if (text.isEmpty())
        return false;
    for (const QString &folder : {QDir::homePath(), QDir::tempPath(), QDir::currentPath()})
        if (folder.size() > 1 && text.contains(folder))
            return true;
    for (const char *prefix : {"/tmp/", "/home/", "/work/", "/root/", "/var/"})
        if (text.contains(QLatin1String(prefix)))
            return true;
    return false;
}

void collectModel(const QAbstractItemModel &model, const QString &owner, QStringList &found)
{
    for (int c = 0; c < model.columnCount(); ++c) {
        const QString header = model.headerData(c, Qt::Horizontal).toString();
        if (holdsMachinePath(header))
            found << owner + QStringLiteral(": ") + header;
    }
    for (int r = 0; r < model.rowCount(); ++r)
        for (int c = 0; c < model.columnCount(); ++c) {
            const QString cell = model.index(r, c).data(Qt::DisplayRole).toString();
            if (holdsMachinePath(cell))
                found << owner + QStringLiteral(": ") + cell;
        }
}

QStringList textsOf(const QWidget &w)
{
    QStringList texts{w.windowTitle()};
    if (const auto *label = qobject_cast<const QLabel *>(&w))
        texts << label->text();
    if (const auto *button = qobject_cast<const QAbstractButton *>(&w))
        texts << button->text();
    if (const auto *edit = qobject_cast<const QLineEdit *>(&w))
        texts << edit->text();
    if (const auto *plain = qobject_cast<const QPlainTextEdit *>(&w))
        texts << plain->toPlainText();
    if (const auto *rich = qobject_cast<const QTextEdit *>(&w))
        texts << rich->toPlainText();
    if (const auto *group = qobject_cast<const QGroupBox *>(&w))
        texts << group->title();
    if (const auto *bar = qobject_cast<const QStatusBar *>(&w))
        texts << bar->currentMessage();
    if (const auto *tabs = qobject_cast<const QTabWidget *>(&w))
        for (int i = 0; i < tabs->count(); ++i)
            texts << tabs->tabText(i);
    return texts;
}

} // namespace

QString displayPath(const QString &path)
{
    const QString home = QDir::homePath();
    const QString clean = QDir::cleanPath(path);
    if (home.size() > 1 && (clean == home || clean.startsWith(home + QLatin1Char('/'))))
        return QStringLiteral("~") + clean.mid(home.size());
    return path;
}

QStringList machinePathsShownIn(const QWidget &root)
{
    QStringList found;
    QList<const QWidget *> widgets{&root};
    for (const QWidget *child : root.findChildren<QWidget *>())
        widgets << child;
    for (const QWidget *w : widgets) {
        if (!w->isVisible())
            continue;
        const QString owner = w->objectName().isEmpty() ? QString::fromLatin1(w->metaObject()->className()) : w->objectName();
        for (const QString &text : textsOf(*w))
            if (holdsMachinePath(text))
                found << owner + QStringLiteral(": ") + text;
        if (const auto *view = qobject_cast<const QAbstractItemView *>(w); view && view->model())
            collectModel(*view->model(), owner, found);
    }
    return found;
}

} // namespace starbench::ui
