#pragma once

#include <QString>
#include <string>

namespace starbench::ui {

// hal::Bench::description in the language installed now. The application words it in
// English, because it is also stored in session headers and printed by the command line;
// the window shows it translated. The forms the composition root and the simulated bench
// write are recognised and their words translated around the names, numbers and paths
// they carry ("simulated bench, profile default (seed 3, real-time clock)" -> "模拟台架，
// 配置 default（种子 3，实时时钟）"); another text is shown as it is.
QString translatedBenchDescription(const std::string &description);

} // namespace starbench::ui
