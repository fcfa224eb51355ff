#include "app/unit_specifications.h"

#include <QDir>
#include <QFile>
#include <QProcessEnvironment>
#include <stdexcept>

namespace starbench::app {

std::vector<UnitSpecification> shippedUnitSpecifications()
{
    std::vector<UnitSpecification> out;
    const QDir dir(QStringLiteral(":/specs"));
    for (const QString &name : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
        QFile file(dir.filePath(name));
        if (!file.open(QIODevice::ReadOnly))
            throw std::runtime_error("cannot open the shipped specification " + name.toStdString());
        const QByteArray json = file.readAll();
        out.push_back(parseUnitSpecification(std::string_view(json.constData(), static_cast<std::size_t>(json.size())),
                                             dir.filePath(name).toStdString()));
    }
    return out;
}

QString labSpecificationFolder()
{
    return QProcessEnvironment::systemEnvironment().value(QStringLiteral("STARBENCH_SPECS_DIR"));
}

std::vector<UnitSpecification> folderUnitSpecifications(const QString &folder)
{
    std::vector<UnitSpecification> out;
    if (folder.isEmpty())
        return out;
    const QDir dir(folder);
    if (!dir.exists())
        throw std::invalid_argument("the specification folder " + folder.toStdString() + " does not exist");
    for (const QString &name : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
        out.push_back(readUnitSpecificationFile(dir.filePath(name).toStdString()));
    return out;
}

std::optional<UnitSpecification> specificationForModel(const std::string &model, const QString &lab_folder)
{
    if (std::optional<UnitSpecification> lab = findUnitSpecification(folderUnitSpecifications(lab_folder), model))
        return lab;
    return findUnitSpecification(shippedUnitSpecifications(), model);
}

QString describeSpecification(const UnitSpecification &specification)
{
    return QStringLiteral("%1 (%2): %3 limits")
        .arg(QString::fromStdString(specification.title), QString::fromStdString(specification.source))
        .arg(specification.limits.size());
}

} // namespace starbench::app
