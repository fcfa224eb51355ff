#include "ui/wizard/wizard_memory.h"

#include <QSettings>

namespace starbench::ui {
namespace {

const QString kOperatorKey = QStringLiteral("wizard/operator");
const QString kModelKey = QStringLiteral("wizard/uut_model");
const QString kEquipmentKey = QStringLiteral("wizard/registered_equipment");
const QString kLastSerialKey = QStringLiteral("wizard/last_uut_serial");

QString procedureGroup(Procedure procedure)
{
    return QStringLiteral("wizard/") + QString::fromStdString(procedureName(procedure));
}

} // namespace

UnitIdentity WizardMemory::identity() const
{
    UnitIdentity identity;
    identity.operator_name = settings_.value(kOperatorKey).toString();
    identity.model = settings_.value(kModelKey).toString();
    identity.registered_equipment = settings_.value(kEquipmentKey).toString();
    return identity;
}

UnitIdentity WizardMemory::lastUnit() const
{
    UnitIdentity unit;
    unit.model = settings_.value(kModelKey).toString();
    unit.serial = settings_.value(kLastSerialKey).toString();
    return unit;
}

QMap<QString, QString> WizardMemory::parameterTexts(Procedure procedure) const
{
    QMap<QString, QString> texts;
    settings_.beginGroup(procedureGroup(procedure));
    for (const QString &key : settings_.childKeys())
        texts.insert(key, settings_.value(key).toString());
    settings_.endGroup();
    return texts;
}

void WizardMemory::rememberRun(Procedure procedure, const UnitIdentity &identity,
                               const QMap<QString, QString> &parameter_texts)
{
    settings_.setValue(kOperatorKey, identity.operator_name);
    settings_.setValue(kModelKey, identity.model);
    settings_.setValue(kEquipmentKey, identity.registered_equipment);
    settings_.setValue(kLastSerialKey, identity.serial);
    settings_.remove(procedureGroup(procedure));
    settings_.beginGroup(procedureGroup(procedure));
    for (auto it = parameter_texts.cbegin(); it != parameter_texts.cend(); ++it)
        settings_.setValue(it.key(), it.value());
    settings_.endGroup();
    settings_.sync();
}

} // namespace starbench::ui
