#include "ui/layout/screen_fit.h"

#include <QGuiApplication>
#include <QHeaderView>
#include <QScreen>
#include <QScrollBar>
#include <QTableView>
#include <QWidget>
#include <algorithm>

namespace starbench::ui {

QSize fittedWindowSize(QSize wanted, QSize available)
{
    if (available.isEmpty())
        return wanted;
    return {std::min(wanted.width(), static_cast<int>(available.width() * kScreenShare)),
            std::min(wanted.height(), static_cast<int>(available.height() * kScreenShare))};
}

void fitToScreen(QWidget &window, QSize wanted)
{
    const QScreen *screen = window.screen() ? window.screen() : QGuiApplication::primaryScreen();
    if (!screen) {
        window.resize(wanted);
        return;
    }
    const QRect available = screen->availableGeometry();
    const QSize size = fittedWindowSize(wanted, available.size());
    window.resize(size);
    window.move(available.center() - QPoint(size.width() / 2, size.height() / 2));
}

void fitColumnsToContents(QTableView &table)
{
    QHeaderView *header = table.horizontalHeader();
    // No stretched last column: on a narrow table it would be squeezed below its header.
    header->setStretchLastSection(false);
    header->setSectionResizeMode(QHeaderView::ResizeToContents);
    header->setTextElideMode(Qt::ElideRight);
}

int heightForRows(const QTableView &table, int rows)
{
    int height = table.horizontalHeader()->isHidden() ? 0 : table.horizontalHeader()->sizeHint().height();
    const int count = std::min(rows, table.model() ? table.model()->rowCount() : 0);
    for (int row = 0; row < count; ++row)
        height +=
            table.rowHeight(row) > 0 ? table.rowHeight(row) : table.verticalHeader()->defaultSectionSize();
    // The frame, and room for a horizontal scroll bar should the columns outgrow the width.
    return height + 2 * table.frameWidth() + table.horizontalScrollBar()->sizeHint().height();
}

} // namespace starbench::ui
