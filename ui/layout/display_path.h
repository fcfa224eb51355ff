#pragma once

#include <QString>
#include <QStringList>

class QWidget;

namespace starbench::ui {

// A path as the window shows it: under the home folder as "~/...", else as it is. Screens
// are shared and photographed; the home folder's absolute name need not be on them.
QString displayPath(const QString &path);

// Every text shown by `root` and its children (labels, buttons, fields, tabs, the status bar,
// tables' cells and headers, the window titles) that holds an absolute path of the machine:
// the home folder, the temporary folder or the working folder, or a path beginning with
// "/tmp/", "/home/", "/work/", "/root/" or "/var/". Each as "object name: text".
QStringList machinePathsShownIn(const QWidget &root);

} // namespace starbench::ui
