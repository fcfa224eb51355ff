#include "ui/i18n/workstation_translator.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>
#include <memory>

namespace starbench::ui {

bool installWorkstationLanguage(QCoreApplication &application, const QString &language)
{
    if (language.isEmpty() || language == QLatin1String("en"))
        return true;
    auto own = std::make_unique<QTranslator>(&application);
    if (!own->load(QStringLiteral(":/i18n/starbench_%1.qm").arg(language)))
        return false;
    QCoreApplication::installTranslator(own.release());
    // Qt's own dialogs and buttons; absent when Qt's translations are not installed.
    auto qt = std::make_unique<QTranslator>(&application);
    if (qt->load(QStringLiteral("qt_%1").arg(language), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt.release());
    return true;
}

} // namespace starbench::ui
