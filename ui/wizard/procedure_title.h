#pragma once

#include "core/plan/plan.h"

#include <QString>

namespace starbench::ui {

// "Single-star temporal error test (te-single)" and the like, translated: the wizard's
// window title, the Test menu and the library's procedure filter.
QString procedureTitle(Procedure procedure);

} // namespace starbench::ui
