#pragma once

#include "core/campaign/campaign_result.h"
#include "core/run/runner.h"
#include "core/session/session_records.h"
#include "core/session/session_store.h"

#include <QSize>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace starbench::ui {

// Everything a report shows about one session: who and what, whether its raw data can
// be trusted, what the analysis found, the lab conditions and the events of the run.
struct ReportInput {
    SessionHeader header;                         // identification: operator, UUT, equipment, software
    SessionIntegrity integrity;                   // verified / not verified / open
    CampaignResult result;
    std::vector<EnvironmentRecord> environment;   // by time
    std::optional<LabLimits> lab_limits;          // the run's limits, drawn on the trend plot
    std::vector<EventRecord> events;              // warnings and errors are listed
    std::vector<std::string> notes;               // the reviewer's or operator's remarks
    std::string generated_utc;                    // ISO 8601; empty: the time of writing
};

// How plots go into the HTML file. Auto: inline SVG (sharp at any zoom), except a plot
// whose SVG exceeds max_inline_svg_bytes (a scatter of thousands of points), which goes
// in as PNG.
enum class HtmlPlotFormat { Auto, InlineSvg, PngDataUri };

struct ReportOptions {
    HtmlPlotFormat html_plots = HtmlPlotFormat::Auto;
    qsizetype max_inline_svg_bytes = 400 * 1024;
    QSize html_plot_size_px{820, 440};  // SVG viewBox or PNG size
    int pdf_resolution_dpi = 300;
};

// A report could not be written; the message names the file and why.
class ReportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace starbench::ui
