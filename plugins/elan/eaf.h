#pragma once
// Reading and writing ELAN annotation documents (EAF 2.x / 3.0) with Qt's XML stream
// classes. Times in EAF are whole milliseconds.

#include "dv/core/tier.h"

#include <QByteArray>
#include <QString>

namespace dv::eaf {

// Parses EAF XML. On failure returns false and *error reads "file:line: problem".
bool parse(const QByteArray &xml, const QString &fileName, TierSet *tiers, QString *error);

// EAF 3.0 XML for the tiers. Interval tiers become time-aligned tiers (empty intervals are
// left out, as gaps); point tiers become tiers of 1 ms annotations. `mediaPath`, when
// set, is recorded as the document's media descriptor.
QByteArray format(const TierSet &tiers, const QString &mediaPath);

} // namespace dv::eaf
