#pragma once
// Runs a long engine operation on a worker thread while a window-modal progress dialog
// shows its progress and offers Cancel. The GUI thread keeps painting; the work must not
// touch widgets, and what it shares with the GUI (a document's project) must not be used
// by anything else meanwhile.

#include "dv/core/progress.h"

#include <QString>

#include <functional>

class QWidget;

namespace dv {

enum class TaskResult { Done, Cancelled, Failed };

// `work` receives a progress callback (thread-safe) that returns false once Cancel was
// pressed; it reports failure by throwing dv::Error (whose message lands in *error) and
// cancellation by throwing dv::Cancelled. `label` is the dialog's text.
TaskResult runInBackground(QWidget *parent, const QString &label, const std::function<void(const ProgressCallback &)> &work,
                           QString *error);

} // namespace dv
