#pragma once

#include "core/session/session_store.h"

#include <QLabel>

namespace starbench::ui {

// The integrity of the open session, large and coloured: green verified, red not
// verified (the data is not to be trusted), amber open.
class IntegrityBanner : public QLabel {
    Q_OBJECT
public:
    explicit IntegrityBanner(QWidget *parent = nullptr);
    void setIntegrity(const SessionIntegrity &integrity);
    void clearIntegrity();
};

} // namespace starbench::ui
