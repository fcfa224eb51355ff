#include "ui/i18n/bench_description.h"

#include <QCoreApplication>
#include <QRegularExpression>

namespace starbench::ui {
namespace {

QString trDescription(const char *text)
{
    return QCoreApplication::translate("BenchDescription", text);
}

QString clockName(const QString &english)
{
    return english == QLatin1String("virtual")
               ? trDescription(QT_TRANSLATE_NOOP("BenchDescription", "virtual clock"))
               : trDescription(QT_TRANSLATE_NOOP("BenchDescription", "real-time clock"));
}

// A configuration's source: its path, or "bench NAME" for a shipped one.
QString sourceName(const QString &english)
{
    if (english.startsWith(QLatin1String("bench ")))
        return trDescription(QT_TRANSLATE_NOOP("BenchDescription", "bench %1"))
            .arg(english.mid(6));
    return english;
}

// "simulated bench, profile P (seed S, C clock)" and the configured variant.
QString simulatedWithProfile(const QRegularExpressionMatch &m)
{
    QString text =
        trDescription(QT_TRANSLATE_NOOP("BenchDescription", "simulated bench, profile %1 (seed %2, %3)"))
            .arg(m.captured(1), m.captured(2), clockName(m.captured(3)));
    if (m.hasCaptured(4) && !m.captured(4).isEmpty())
        text += trDescription(QT_TRANSLATE_NOOP("BenchDescription", ", configured by %1"))
                    .arg(sourceName(m.captured(4)));
    return text;
}

// "bench configured by F: DEVICES; real-time clock[; sim devices: profile P, seed S][; the sensor note]".
QString configured(const QRegularExpressionMatch &m)
{
    QString text =
        trDescription(QT_TRANSLATE_NOOP("BenchDescription", "bench configured by %1: %2; %3"))
            .arg(sourceName(m.captured(1)), m.captured(2).trimmed(), clockName(QStringLiteral("real-time")));
    if (!m.captured(3).isEmpty())
        text += QStringLiteral("; ") +
                trDescription(QT_TRANSLATE_NOOP("BenchDescription", "sim devices: profile %1, seed %2"))
                    .arg(m.captured(3), m.captured(4));
    if (!m.captured(5).isEmpty())
        text += QStringLiteral("; ") +
                trDescription(QT_TRANSLATE_NOOP(
                    "BenchDescription", "star sensor simulated locally; it does not see the remote table"));
    return text;
}

} // namespace

QString translatedBenchDescription(const std::string &description)
{
    const QString english = QString::fromStdString(description);
    static const QRegularExpression with_profile(QStringLiteral(
        R"(^simulated bench, profile (.+) \(seed (\d+), (virtual|real-time) clock\)(?:, configured by (.+))?$)"));
    static const QRegularExpression plain(
        QStringLiteral(R"(^simulated bench \(seed (\d+), (virtual|real-time) clock\)$)"));
    static const QRegularExpression mixed(QStringLiteral(
        R"(^bench configured by (.+?):(.*?); real-time clock(?:; sim devices: profile (.+), seed (\d+))?)"
        R"((; star sensor simulated locally; it does not see the remote table)?$)"));
    if (const QRegularExpressionMatch m = with_profile.match(english); m.hasMatch())
        return simulatedWithProfile(m);
    if (const QRegularExpressionMatch m = plain.match(english); m.hasMatch())
        return trDescription(QT_TRANSLATE_NOOP("BenchDescription", "simulated bench (seed %1, %2)"))
            .arg(m.captured(1), clockName(m.captured(2)));
    if (const QRegularExpressionMatch m = mixed.match(english); m.hasMatch())
        return configured(m);
    return english;
}

} // namespace starbench::ui
