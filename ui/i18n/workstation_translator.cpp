#include "ui/i18n/workstation_translator.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QTranslator>
#include <memory>
#include <vector>

namespace starbench::ui {
namespace {

// The workstation's translators are children of the application under this name, so a
// switch can take the previous language's away.
const char *const kTranslatorName = "starbench-language";

void removeInstalledLanguage(QCoreApplication &application)
{
    const QList<QTranslator *> installed =
        application.findChildren<QTranslator *>(QLatin1String(kTranslatorName), Qt::FindDirectChildrenOnly);
    for (QTranslator *t : installed) {
        QCoreApplication::removeTranslator(t);
        delete t;
    }
}

// Installs `translator` as a named child of the application.
void install(QCoreApplication &application, std::unique_ptr<QTranslator> translator)
{
    translator->setObjectName(QLatin1String(kTranslatorName));
    translator->setParent(&application);
    QCoreApplication::installTranslator(translator.release());
}

} // namespace

bool installWorkstationLanguage(QCoreApplication &application, const QString &language)
{
    if (language.isEmpty() || language == QLatin1String("en")) {
        removeInstalledLanguage(application);
        return true;
    }
    auto own = std::make_unique<QTranslator>();
    if (!own->load(QStringLiteral(":/i18n/starbench_%1.qm").arg(language)))
        return false;  // the language in force stays
    removeInstalledLanguage(application);
    install(application, std::move(own));
    // Qt's own dialogs and buttons; absent when Qt's translations are not installed.
    auto qt = std::make_unique<QTranslator>();
    if (qt->load(QStringLiteral("qt_%1").arg(language), QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        install(application, std::move(qt));
    return true;
}

} // namespace starbench::ui
