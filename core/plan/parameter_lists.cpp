#include "core/plan/parameter_lists.h"

#include "core/plan/acceptance_include.h"
#include "core/plan/procedure_names.h"

#include <QLocale>
#include <QString>
#include <QStringList>
#include <optional>
#include <stdexcept>
#include <utility>

namespace starbench {
namespace {

// Each entry with its number for messages; QString's split and toDouble as the command
// line has always read them (C locale, exponents allowed).
QStringList entriesOf(std::string_view text)
{
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size())).split(QLatin1Char(','));
}

// The list's entry `index` (from 0) as typed is not `expected`.
[[noreturn]] void refuseEntry(const std::string &name, qsizetype index, qsizetype count, const QString &entry,
                              const std::string &expected)
{
    throw ListEntryError(name, static_cast<std::size_t>(index) + 1, static_cast<std::size_t>(count),
                         entry.trimmed().toStdString(), expected);
}

} // namespace

ListEntryError::ListEntryError(const std::string &parameter, std::size_t entry, std::size_t count, std::string text,
                               std::string expected)
    : std::invalid_argument("plan parameter " + parameter + ": entry " + std::to_string(entry) + " of "
                            + std::to_string(count) + ", \"" + text + "\", is not " + expected),
      entry_(entry), count_(count), text_(std::move(text)), expected_(std::move(expected))
{
}

std::vector<double> parseNumberList(std::string_view text, const std::string &name)
{
    const QStringList entries = entriesOf(text);
    std::vector<double> values;
    for (qsizetype k = 0; k < entries.size(); ++k) {
        bool ok = false;
        const double value = entries[k].trimmed().toDouble(&ok);
        if (!ok)
            refuseEntry(name, k, entries.size(), entries[k], "a number");
        values.push_back(value);
    }
    return values;
}

std::vector<RateAxis> parseRateAxisList(std::string_view text, const std::string &name)
{
    const QStringList entries = entriesOf(text);
    std::vector<RateAxis> axes;
    for (qsizetype k = 0; k < entries.size(); ++k) {
        const std::optional<RateAxis> axis = kRateAxisNames.find(entries[k].trimmed().toStdString());
        if (!axis)
            refuseEntry(name, k, entries.size(), entries[k], kRateAxisNames.expected());
        axes.push_back(*axis);
    }
    return axes;
}

std::string numberListText(const std::vector<double> &values, std::string_view separator)
{
    std::string text;
    for (std::size_t k = 0; k < values.size(); ++k)
        text += (k ? std::string(separator) : std::string())
                + QString::number(values[k], 'g', QLocale::FloatingPointShortest).toStdString();
    return text;
}

std::string rateAxisListText(const std::vector<RateAxis> &axes, std::string_view separator)
{
    std::string text;
    for (std::size_t k = 0; k < axes.size(); ++k)
        text += (k ? std::string(separator) : std::string()) + rateAxisName(axes[k]);
    return text;
}

std::vector<Procedure> parseAcceptanceIncludeList(std::string_view text)
{
    std::vector<std::string> names;
    for (const QString &name : entriesOf(text))
        if (!name.trimmed().isEmpty())
            names.push_back(name.trimmed().toStdString());
    return acceptanceIncludeFromNames(names);
}

std::string acceptanceIncludeListText(const std::vector<Procedure> &include)
{
    std::string text;
    for (std::size_t k = 0; k < include.size(); ++k)
        text += (k ? "," : "") + procedureName(include[k]);
    return text;
}

} // namespace starbench
