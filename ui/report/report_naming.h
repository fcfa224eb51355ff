#pragma once

#include <QDateTime>
#include <QString>

namespace starbench::ui {

// The name a session's report is proposed under, without its extension:
// <model>-<serial>-<procedure>-<yyyyMMdd>T<HHmmss>Z, the time the session's UTC creation
// ("VHP-ST_20-SN-0042-te-single-20260312T101500Z"). Characters a file name should not
// carry become '_'; an empty model or serial is left out. The wizard's results page and
// the reviewer's export both propose it.
QString reportFileName(const QString &uut_model, const QString &uut_serial, const QString &procedure,
                       const QDateTime &created_utc);

} // namespace starbench::ui
