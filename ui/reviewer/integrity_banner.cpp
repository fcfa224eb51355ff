#include "ui/reviewer/integrity_banner.h"

#include "ui/reviewer/session_review.h"

#include <QRegularExpression>

namespace starbench::ui {

QString shortenedDigests(const QString &text)
{
    static const QRegularExpression digest(QStringLiteral("\\b([0-9a-fA-F]{16})[0-9a-fA-F]{48}\\b"));
    QString out = text;
    return out.replace(digest, QStringLiteral("\\1…"));
}

IntegrityBanner::IntegrityBanner(QWidget *parent, bool compact) : QLabel(parent), compact_(compact)
{
    setWordWrap(true);
    setTextInteractionFlags(Qt::TextSelectableByMouse);
    setMargin(compact ? 4 : 8);
}

void IntegrityBanner::setIntegrity(const SessionIntegrity &integrity)
{
    const QString text = integrityBannerText(integrity);
    setText(compact_ ? shortenedDigests(text) : text);
    setToolTip(compact_ ? text : QString());
    const bool intact_so_far = integrity.problem.empty();
    const char *colours = !integrity.closed && intact_so_far ? "background:#fff3cd; color:#7a5200; border:2px solid #d4a017;"
        : integrity.verified                                 ? "background:#e6f4e6; color:#145214; border:2px solid #2e8b2e;"
                                                             : "background:#fde2e2; color:#8b0000; border:3px solid #c00000; font-weight:bold;";
    setStyleSheet(QStringLiteral("QLabel { font-size: %1pt; %2 }").arg(compact_ ? 10 : 12).arg(QLatin1String(colours)));
}

void IntegrityBanner::clearIntegrity()
{
    setText({});
    setToolTip({});
    setStyleSheet({});
}

} // namespace starbench::ui
