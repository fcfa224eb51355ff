#include "ui/reviewer/integrity_banner.h"

#include "ui/reviewer/session_review.h"

namespace starbench::ui {

IntegrityBanner::IntegrityBanner(QWidget *parent) : QLabel(parent)
{
    setWordWrap(true);
    setTextInteractionFlags(Qt::TextSelectableByMouse);
    setMargin(8);
}

void IntegrityBanner::setIntegrity(const SessionIntegrity &integrity)
{
    setText(integrityBannerText(integrity));
    const bool intact_so_far = integrity.problem.empty();
    const char *colours = !integrity.closed && intact_so_far ? "background:#fff3cd; color:#7a5200; border:2px solid #d4a017;"
        : integrity.verified                                 ? "background:#e6f4e6; color:#145214; border:2px solid #2e8b2e;"
                                                             : "background:#fde2e2; color:#8b0000; border:3px solid #c00000; font-weight:bold;";
    setStyleSheet(QStringLiteral("QLabel { font-size: 12pt; %1 }").arg(QLatin1String(colours)));
}

void IntegrityBanner::clearIntegrity()
{
    setText({});
    setStyleSheet({});
}

} // namespace starbench::ui
