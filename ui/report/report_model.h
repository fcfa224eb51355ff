#pragma once

#include "ui/report/report_input.h"

#include <QString>
#include <QStringList>
#include <functional>
#include <variant>
#include <vector>

class QwtPlot;

namespace starbench::ui {

// The content of a report, independent of its file format: sections of paragraphs,
// tables and plots. Both writers render the same model, so the HTML and the PDF report
// say the same thing.

// How a cell or paragraph is marked: a pass, a failure, something to look at.
enum class ReportTone { Normal, Good, Bad, Caution };

struct ReportCell {
    QString text;
    ReportTone tone = ReportTone::Normal;
};

struct ReportTable {
    QString caption;
    QStringList header;
    std::vector<std::vector<ReportCell>> rows;
};

struct ReportParagraph {
    QString text;
    ReportTone tone = ReportTone::Normal;
    bool banner = false;  // shown large and framed (the integrity of the data, the verdict)
};

struct ReportPlot {
    QString title;
    QString caption;                     // what the plot shows
    std::function<void(QwtPlot &)> build; // one of the ui/plots builders
};

using ReportBlock = std::variant<ReportParagraph, ReportTable, ReportPlot>;

struct ReportSection {
    QString title;
    std::vector<ReportBlock> blocks;

    void addParagraph(QString text, ReportTone tone = ReportTone::Normal, bool banner = false);
    void addParagraph(ReportParagraph paragraph);
    void addTable(ReportTable table);
    void addPlot(ReportPlot plot);
};

struct ReportModel {
    QString title;
    QString generated_utc;
    std::vector<ReportSection> sections;
};

// Builds the model of a report. The plots' build functions refer to `input`, which must
// outlive the model.
ReportModel buildReportModel(const ReportInput &input);

int reportPlotCount(const ReportModel &model);

// The sections of the analysis results (TE, static TE, HSFE, LSFE, budget), for
// buildReportModel.
void appendResultSections(const CampaignResult &result, std::vector<ReportSection> &sections);

} // namespace starbench::ui
