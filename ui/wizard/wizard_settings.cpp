#include "ui/wizard/wizard_settings.h"

#include "core/campaign/campaign_checks.h"
#include "ui/settings/workstation_settings.h"
#include "ui/wizard/wizard_context.h"

namespace starbench::ui {

void applyWorkstationValues(const WorkstationValues &values, WizardContext &context)
{
    context.limits.clear();
    // A limit the analysis refuses (a name an older version took, such as bias.total) would
    // fail the analysis after the whole run: it is left out here, and the settings dialog
    // names it as a problem.
    for (auto it = values.limits_arcsec.cbegin(); it != values.limits_arcsec.cend(); ++it)
        if (!limitRefusal(it.key().toStdString()))
            context.limits[it.key().toStdString()] = it.value();
    if (!values.sessions_folder.isEmpty())
        context.sessions_folder = values.sessions_folder;
    context.reports_folder = values.reports_folder;
    context.max_link_loss_share = values.max_link_loss_pct / 100.0;
}

} // namespace starbench::ui
