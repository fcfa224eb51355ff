#pragma once

#include "core/session/session_store.h"

#include <QLabel>

namespace starbench::ui {

// The integrity of the open session, large and coloured: green verified, red not
// verified (the data is not to be trusted), amber open. A compact banner (side by side,
// two in a row; 10 pt) shows each SHA-256 digest by its first 16 digits, the whole text in
// its tool tip: a 64-digit word cannot wrap, and two of them would widen the window past a
// laptop's screen.
class IntegrityBanner : public QLabel {
    Q_OBJECT
public:
    explicit IntegrityBanner(QWidget *parent = nullptr, bool compact = false);
    void setIntegrity(const SessionIntegrity &integrity);
    void clearIntegrity();

private:
    bool compact_;
};

// The banner's text with every SHA-256 digest cut to its first 16 digits and "…".
QString shortenedDigests(const QString &text);

} // namespace starbench::ui
