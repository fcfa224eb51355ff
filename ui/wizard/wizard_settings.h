#pragma once

namespace starbench::ui {

struct WizardContext;
struct WorkstationValues;

// The workstation settings a test wizard takes: the specification limits, the
// sessions folder when one is set (an empty one keeps the context's, the application's
// default), the reports folder and the link loss share the bench check accepts. The window applies them as each wizard opens, so that limits saved in
// Settings reach the next test without a restart, and a test already open keeps the
// limits it started with.
void applyWorkstationValues(const WorkstationValues &values, WizardContext &context);

} // namespace starbench::ui
