#pragma once

#include <QStringList>
#include <QTextStream>

namespace starbench::app {

// `starbench spots [options] IMAGE...`: detects and centroids the star spots of image
// files (FITS, 16-/8-bit PNG and TIFF, PGM) and prints them as a table or as JSON.
// arguments start with the subcommand's own name. Returns the exit code: 0 done,
// 1 an image could not be read or measured, 2 bad arguments.
int runSpotsCommand(const QStringList &arguments, QTextStream &out, QTextStream &err);

} // namespace starbench::app
