#pragma once

#include <QLabel>
#include <QTimer>
#include <QWidget>

namespace starbench::hal {
struct Bench;
}

namespace starbench::ui {

// Every device of the bench with its state and latest reading, refreshed once a second.
class DevicePanel : public QWidget {
    Q_OBJECT
public:
    explicit DevicePanel(hal::Bench &bench, QWidget *parent = nullptr);
    void refresh();

private:
    hal::Bench &bench_;
    QLabel *turntable_;
    QLabel *star_simulator_;
    QLabel *sensor_;
    QLabel *environment_;
    QTimer timer_;
};

} // namespace starbench::ui
