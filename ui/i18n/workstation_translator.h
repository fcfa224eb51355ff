#pragma once

#include <QString>

class QCoreApplication;

namespace starbench::ui {

// Installs the translations of `language` on the application: "en" (the source language)
// needs none; "zh_CN" installs the workstation's own (resources/translations, compiled
// into the ui library under :/i18n) and Qt's. Returns false, installing nothing, when the
// language has no compiled translation.
bool installWorkstationLanguage(QCoreApplication &application, const QString &language);

} // namespace starbench::ui
