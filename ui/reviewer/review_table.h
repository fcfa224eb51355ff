#pragma once

#include <QStringList>

class QTableWidget;
class QWidget;

namespace starbench::ui {

// A read-only table of the reviewer: the header's columns, no row numbers, columns as wide
// as their contents (fitColumnsToContents), named `name` for tests.
QTableWidget *makeReviewTable(const QStringList &header, QWidget *parent, const QString &name);

// Fills row `row` (already there) with one text per column.
void setReviewTableRow(QTableWidget *table, int row, const QStringList &cells);

} // namespace starbench::ui
