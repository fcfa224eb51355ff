#include "ui/report/report_naming.h"

#include <QRegularExpression>
#include <QStringList>

namespace starbench::ui {
namespace {

QString filePart(const QString &text)
{
    static const QRegularExpression unsafe(QStringLiteral("[^A-Za-z0-9._-]+"));
    QString part = text.trimmed();
    part.replace(unsafe, QStringLiteral("_"));
    return part;
}

} // namespace

QString reportFileName(const QString &uut_model, const QString &uut_serial, const QString &procedure,
                       const QDateTime &created_utc)
{
    QStringList parts;
    for (const QString &text : {uut_model, uut_serial, procedure})
        if (!filePart(text).isEmpty())
            parts << filePart(text);
    if (created_utc.isValid())
        parts << created_utc.toUTC().toString(QStringLiteral("yyyyMMdd'T'HHmmss'Z'"));
    return parts.join(QLatin1Char('-'));
}

} // namespace starbench::ui
