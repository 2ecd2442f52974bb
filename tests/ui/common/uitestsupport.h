#pragma once
// Shared by the GUI tests: a project built from the real GRID clip with words and phones,
// a project from the synthetic sample corpus with its ground truth, and screenshots.

#include "dv/core/geometry.h"

#include <QImage>
#include <QString>
#include <QTemporaryDir>

#include <string>
#include <vector>

class QWidget;

namespace dvtest {

// Creates <dir>/grid.dvproj holding the GRID clip "swwp2s" (25 fps, 75 frames) with a
// words tier from its .align file and a phones tier made by splitting each word evenly
// into its phones, and the clip "bbaf2n" without labels. Returns the project path.
QString makeGridProject(const QTemporaryDir &dir);

// Generates `sentences` utterances of the synthetic sample corpus (320 x 240, the shipped
// labels, no audio, seed 1) in <dir>/corpus/ and imports them into <dir>/sample.dvproj,
// with no annotations. Returns the project path.
QString makeSampleProject(const QTemporaryDir &dir, int sentences);

// The true landmarks of every frame of the sample utterance `name` made by
// makeSampleProject (image pixels, one shape per frame).
std::vector<dv::Shape2d> sampleGroundTruth(const QTemporaryDir &dir, const std::string &name);

// Writes the widget's pixels to $DV_SCREENSHOT_DIR/<name>.png (if the variable is set);
// returns the grabbed image.
QImage screenshot(QWidget *widget, const QString &name);

} // namespace dvtest
