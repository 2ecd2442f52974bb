#pragma once
// Shared by the GUI tests: a project built from the real GRID clip with words and phones,
// screenshots, and a fresh plugin manager.

#include <QImage>
#include <QString>
#include <QTemporaryDir>

class QWidget;

namespace dvtest {

// Creates <dir>/grid.dvproj holding the GRID clip "swwp2s" (25 fps, 75 frames) with a
// words tier from its .align file and a phones tier made by splitting each word evenly
// into its phones, and the clip "bbaf2n" without labels. Returns the project path.
QString makeGridProject(const QTemporaryDir &dir);

// Writes the widget's pixels to $DV_SCREENSHOT_DIR/<name>.png (if the variable is set);
// returns the grabbed image.
QImage screenshot(QWidget *widget, const QString &name);

} // namespace dvtest
