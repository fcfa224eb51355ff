#include "ui/report/report_model.h"

namespace starbench::ui {

// Out of line: GCC 12 warns about uninitialised QStringList members of the variant's
// other alternatives when these are inlined into the section builders.
void ReportSection::addParagraph(QString text, ReportTone tone, bool banner)
{
    blocks.emplace_back(std::in_place_type<ReportParagraph>, ReportParagraph{std::move(text), tone, banner});
}

void ReportSection::addParagraph(ReportParagraph paragraph)
{
    blocks.emplace_back(std::in_place_type<ReportParagraph>, std::move(paragraph));
}

void ReportSection::addTable(ReportTable table) { blocks.emplace_back(std::in_place_type<ReportTable>, std::move(table)); }

void ReportSection::addPlot(ReportPlot plot) { blocks.emplace_back(std::in_place_type<ReportPlot>, std::move(plot)); }

} // namespace starbench::ui
