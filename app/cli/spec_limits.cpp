#include "app/cli/spec_limits.h"

#include "app/unit_specifications.h"
#include "core/campaign/campaign_checks.h"

#include <cmath>
#include <stdexcept>

namespace starbench::app {

SpecificationLimits parseSpecificationLimits(const QStringList &entries)
{
    SpecificationLimits limits;
    for (const QString &entry : entries) {
        const qsizetype eq = entry.indexOf(QLatin1Char('='));
        if (eq <= 0)
            throw std::invalid_argument("--limit \"" + entry.toStdString() + "\": expected quantity=arcsec");
        const std::string quantity = entry.left(eq).toStdString();
        if (const std::optional<std::string> refusal = limitRefusal(quantity))
            throw std::invalid_argument("--limit \"" + entry.toStdString() + "\": " + *refusal);
        bool ok = false;
        const double value = entry.mid(eq + 1).toDouble(&ok);
        if (!ok || !std::isfinite(value) || value <= 0.0)
            throw std::invalid_argument("--limit \"" + entry.toStdString() + "\": the limit must be a positive number of arcsec");
        limits[quantity] = value;
    }
    return limits;
}

std::optional<UnitSpecification> chosenSpecification(bool option_set, const QString &option_value,
                                                     const std::string &uut_model)
{
    if (!option_set)
        return specificationForModel(uut_model);
    if (option_value == QLatin1String("none"))
        return std::nullopt;
    return readUnitSpecificationFile(option_value.toStdString());
}

} // namespace starbench::app
