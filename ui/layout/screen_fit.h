#pragma once

#include <QSize>

class QTableView;
class QWidget;

namespace starbench::ui {

// How the windows and tables fit the screen they open on (1366 x 768 laptops to
// 1920 x 1080 and beyond): a window takes the size it wants, shrunk into the screen's
// available area; a table's columns are as wide as their headers and contents.

// `wanted` shrunk to at most `kScreenShare` of `available` in each direction.
QSize fittedWindowSize(QSize wanted, QSize available);
inline constexpr double kScreenShare = 0.94;

// Resizes a top-level `window` to fittedWindowSize on its screen and centres it there.
void fitToScreen(QWidget &window, QSize wanted);

// Every column as wide as its header's text and its contents, kept so as rows change (a
// narrow table scrolls sideways rather than cut a header).
void fitColumnsToContents(QTableView &table);

// The height that shows the header, `rows` rows and the frame, without scrolling.
int heightForRows(const QTableView &table, int rows);

} // namespace starbench::ui
