#include "ui/reviewer/archive_search.h"

#include <QCoreApplication>
#include <QDate>

namespace starbench::ui {
namespace {

// lupdate files a free tr() call under its namespace, so the lookup uses that context.
QString tr(const char *text) { return QCoreApplication::translate("starbench::ui", text); }

void setIfGiven(const QString &text, std::optional<std::string> &value)
{
    if (!text.trimmed().isEmpty())
        value = text.trimmed().toStdString();
}

// The day typed into a date field; `error` names the field when it is not a date.
std::optional<QDate> dayOf(const QString &text, const QString &field, QString &error)
{
    if (text.trimmed().isEmpty())
        return std::nullopt;
    const QDate day = QDate::fromString(text.trimmed(), Qt::ISODate);
    if (!day.isValid() && error.isEmpty())
        error = tr("%1 \"%2\" is not a date: give YYYY-MM-DD").arg(field, text.trimmed());
    return day.isValid() ? std::optional<QDate>(day) : std::nullopt;
}

} // namespace

ArchiveSearch archiveSearchOf(const ArchiveSearchFields &fields)
{
    ArchiveSearch out;
    archive::SessionFilter &f = out.filter;
    setIfGiven(fields.serial, f.serial);
    setIfGiven(fields.model, f.model);
    setIfGiven(fields.procedure, f.procedure);
    setIfGiven(fields.operator_name, f.operator_name);
    setIfGiven(fields.bench_role, f.bench_role);
    f.passed = fields.passed;
    const std::optional<QDate> from = dayOf(fields.from_date, tr("From"), out.error);
    const std::optional<QDate> to = dayOf(fields.to_date, tr("To"), out.error);
    if (!out.error.isEmpty())
        return out;
    if (from && to && *to < *from) {
        out.error = tr("The date range ends (%1) before it begins (%2)")
                        .arg(to->toString(Qt::ISODate), from->toString(Qt::ISODate));
        return out;
    }
    // created_utc is ISO 8601 text: a day compares before every time of that day.
    if (from)
        f.since_utc = from->toString(Qt::ISODate).toStdString();
    if (to)
        f.until_utc = to->addDays(1).toString(Qt::ISODate).toStdString();
    return out;
}

} // namespace starbench::ui
