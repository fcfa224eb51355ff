#pragma once

#include <QImage>
#include <QPointF>
#include <QVector>
#include <QWidget>
#include <cstdint>
#include <optional>

namespace starbench::ui {

// Paints an image scaled to fit, keeping its aspect ratio, with an optional pixel grid,
// rings around marked points and a crosshair at one point. Points are in image
// coordinates with pixel centres at integers (the pixel (0, 0) spans -0.5..0.5). A left
// click on the image reports the image point under the mouse.
class ImageCanvas : public QWidget {
    Q_OBJECT
public:
    explicit ImageCanvas(bool pixel_grid, QWidget *parent = nullptr);
    void setImage(const QImage &image, std::optional<QPointF> crosshair_px, QVector<QPointF> rings_px = {});
    QSize sizeHint() const override { return {420, 420}; }

    // Where the image point lands in the widget, and back; nothing outside the image.
    QPointF widgetPointOf(const QPointF &image_px) const;
    std::optional<QPointF> imagePointAt(const QPointF &widget_pos) const;
    // Images painted at least once since they were set (each new image counts once).
    std::uint64_t imagesPainted() const { return images_painted_; }

signals:
    void imageClicked(QPointF image_px);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;

private:
    QRectF targetRect() const;

    QImage image_;
    std::optional<QPointF> crosshair_px_;
    QVector<QPointF> rings_px_;
    bool pixel_grid_;
    bool painted_ = true;
    std::uint64_t images_painted_ = 0;
};

} // namespace starbench::ui
