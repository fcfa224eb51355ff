#pragma once

#include <QString>

class QCoreApplication;

namespace starbench::ui {

// Installs the translations of `language` on the application in place of the language
// installed before: "en" (the source language) needs none; "zh_CN" installs the
// workstation's own (resources/translations, compiled into the ui library under :/i18n)
// and Qt's. Returns false, changing nothing, when the language has no compiled
// translation. Texts already shown keep their language: widgets take theirs when built.
bool installWorkstationLanguage(QCoreApplication &application, const QString &language);

} // namespace starbench::ui
