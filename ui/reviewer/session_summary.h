#pragma once

#include <QDateTime>
#include <QString>

namespace starbench::ui {

// Whether a session file's raw data can be trusted, as found when it was opened.
enum class SessionIntegrityState {
    Verified,  // closed, and the stored SHA-256 matches the raw data
    Tampered,  // the raw data, its chain or its guards do not match (see problem); open or closed
    Open,      // never closed: no digest yet, and every commit so far intact
    Damaged,   // not readable as a session at all (see problem)
};

// The verdict of a session's latest stored analysis against its specification limits.
enum class SessionVerdict {
    Pass,         // every check passed
    Fail,         // at least one check failed
    NoLimits,     // analysed, but without limits
    NotAnalysed,  // no analysis stored
    Unknown,      // the file could not be read, or its latest result is unreadable
};

// One row of the session library: what a .starbench file is about, read without
// analysing it.
struct SessionSummary {
    QString path;
    QString file_name;
    QString uut_serial;
    QString uut_model;
    QString procedure;
    QString operator_name;
    QString created_utc;  // ISO 8601 as stored
    QDateTime created;    // parsed; invalid when the text is not ISO 8601
    SessionVerdict verdict = SessionVerdict::Unknown;
    int failed_checks = 0;
    int checks = 0;
    int analyses = 0;
    SessionIntegrityState integrity = SessionIntegrityState::Damaged;
    QString problem;      // the integrity problem or why the file is not a session
};

// Opens `path` read-only (verifying a closed session's digest) and summarises it. Never
// throws: a file that is not a session or is damaged comes back as Damaged with the
// reason in `problem`. Safe to call from any thread (each call opens its own connection).
SessionSummary summariseSessionFile(const QString &path);

// Short names for tables and filters ("VERIFIED", "PASS", ...), translated.
QString integrityStateName(SessionIntegrityState state);
QString verdictName(SessionVerdict verdict);

} // namespace starbench::ui
