#include "ui/reviewer/review_table.h"

#include "ui/layout/screen_fit.h"

#include <QHeaderView>
#include <QTableWidget>

namespace starbench::ui {

QTableWidget *makeReviewTable(const QStringList &header, QWidget *parent, const QString &name)
{
    auto *table = new QTableWidget(0, static_cast<int>(header.size()), parent);
    table->setObjectName(name);
    table->setHorizontalHeaderLabels(header);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    fitColumnsToContents(*table);
    table->verticalHeader()->setVisible(false);
    return table;
}

void setReviewTableRow(QTableWidget *table, int row, const QStringList &cells)
{
    for (int c = 0; c < cells.size(); ++c)
        table->setItem(row, c, new QTableWidgetItem(cells[c]));
}

} // namespace starbench::ui
