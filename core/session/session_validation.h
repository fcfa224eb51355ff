#pragma once

#include "core/session/session_records.h"
#include "core/session/session_store.h"

namespace starbench {

// Checks records before they reach a session file; throws std::invalid_argument naming
// the record and the field.
void validateSessionHeader(const SessionHeader &header);
void validateStepRecords(const StepRecords &step);
void validateEvent(const EventRecord &event);
void validateCapture(const CaptureRecord &capture);

} // namespace starbench
