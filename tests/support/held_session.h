#pragma once

// An open session as a run that lost its bench leaves it (exit 5, one step committed),
// and the loss of commits a damaged write-ahead log causes, made the way the loss shows:
// the commit record beside the file names commits the file no longer holds.
#include "starbench_process.h"

#include <QFile>
#include <QStringList>

namespace starbench::testing_support {

// Records a te-single run whose simulated table stops answering after three commands;
// returns "" or what went wrong.
inline QString recordHeldSession(const QString &path)
{
    const StarbenchOutcome r = runStarbench(
        {QStringLiteral("run"), QStringLiteral("te-single"), QStringLiteral("--param"),
         QStringLiteral("te_single.positions=6"), QStringLiteral("--param"), QStringLiteral("te_single.captures=5"),
         QStringLiteral("--set"), QStringLiteral("faults.turntable_comm_loss_after=3"), QStringLiteral("--out"), path});
    return r.exit_code == 5 ? QString() : QStringLiteral("held run: exit %1\n%2%3").arg(r.exit_code).arg(r.out, r.err);
}

// Moves the commit record ("starbench-head 1 SEQ STEPS SHA") `steps` commits ahead of the file.
inline bool advanceCommitRecord(const QString &session_path, int steps)
{
    QFile record(session_path + QStringLiteral("-head"));
    if (!record.open(QIODevice::ReadOnly))
        return false;
    QStringList fields = QString::fromLatin1(record.readAll()).split(QLatin1Char(' '));
    record.close();
    if (fields.size() != 5)
        return false;
    fields[2] = QStringLiteral("%1").arg(fields[2].toLongLong() + 2 * steps, 12, 10, QLatin1Char('0'));
    fields[3] = QStringLiteral("%1").arg(fields[3].toInt() + steps, 9, 10, QLatin1Char('0'));
    if (!record.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return false;
    return record.write(fields.join(QLatin1Char(' ')).toLatin1()) > 0;
}

} // namespace starbench::testing_support
