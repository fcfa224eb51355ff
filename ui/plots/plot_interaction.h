#pragma once

class QwtPlot;
class QwtPlotZoomer;

namespace starbench::ui {

// What every result plot offers: drag a rectangle with the left button to zoom (Shift +
// right button steps back, Ctrl + right button returns to the whole plot), drag with the
// middle button to pan, the coordinates under the mouse as a readout, and a right-click
// menu that exports the plot as PNG, SVG or CSV (ui/plots/plot_export). Call it once the
// plot holds its data: the zoom starts from the current axes. Returns the zoomer.
QwtPlotZoomer *addPlotInteraction(QwtPlot &plot);

} // namespace starbench::ui
