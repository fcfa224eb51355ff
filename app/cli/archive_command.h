#pragma once

#include "core/session/session_records.h"

#include <optional>
#include <QStringList>
#include <QTextStream>
#include <string>
#include <vector>

namespace starbench::app {

// `starbench archive migrate|push|sync|queue|pull|verify|list|show|trend ...`: the lab
// archive (docs/ARCHIVE.md). 0 done, 1 refused or failed (the archive's words on stderr),
// 2 bad input.
int runArchiveCommand(const QStringList &arguments, QTextStream &out, QTextStream &err);

// Queues a closed session for the archive when STARBENCH_ARCHIVE_QUEUE names a queue
// folder (what `starbench run` does at closing); says so on `out`. Never throws: a
// queue that cannot be written is a warning on `err`, the session stays as it is.
void queueClosedSession(const QString &session_path, QTextStream &out, QTextStream &err);
// `starbench run --registered-equipment NAME:SERIAL`: each item as the archive's equipment
// registry has it (read service), with its calibration due date, and in `events` one
// event text per item naming its certificate (registryEquipmentEvent, for the session).
// Throws std::invalid_argument for a malformed entry, one the registry does not hold, or an
// archive that cannot be read.
std::vector<CalibratedEquipment> registeredEquipment(const QStringList &entries, std::vector<std::string> &events);

// The same without the words: the queue folder it went to, or nothing (no queue is set, or it
// could not be written: `error` says why). The window queues through this.
std::optional<QString> queueForArchive(const QString &session_path, QString *error = nullptr);

} // namespace starbench::app
