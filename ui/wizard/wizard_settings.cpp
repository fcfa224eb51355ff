#include "ui/wizard/wizard_settings.h"

#include "ui/settings/workstation_settings.h"
#include "ui/wizard/wizard_context.h"

namespace starbench::ui {

void applyWorkstationValues(const WorkstationValues &values, WizardContext &context)
{
    context.limits.clear();
    for (auto it = values.limits_arcsec.cbegin(); it != values.limits_arcsec.cend(); ++it)
        context.limits[it.key().toStdString()] = it.value();
    if (!values.sessions_folder.isEmpty())
        context.sessions_folder = values.sessions_folder;
    context.reports_folder = values.reports_folder;
}

} // namespace starbench::ui
