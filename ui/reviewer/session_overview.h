#pragma once

#include "ui/reviewer/session_review.h"

#include <QWidget>
#include <memory>

class QFormLayout;
class QPlainTextEdit;
class QTableWidget;

namespace starbench::ui {

// The "who, what, where" of a session: identification, equipment, how the steps ended,
// the lab conditions (min / mean / max) and the bench it was recorded on.
class SessionOverview : public QWidget {
    Q_OBJECT
public:
    explicit SessionOverview(QWidget *parent = nullptr);
    void setSession(const std::shared_ptr<const ReviewedSession> &session);
    // The value shown for a field ("Unit serial", "Procedure", ...), for tests.
    QString fieldText(const QString &label) const;

private:
    QFormLayout *identification_;
    QTableWidget *equipment_;
    QTableWidget *lab_;
    QPlainTextEdit *bench_;
};

} // namespace starbench::ui
