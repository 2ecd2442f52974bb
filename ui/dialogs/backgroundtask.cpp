#include "backgroundtask.h"

#include "dv/core/error.h"
#include "dv/plugin/qtconvert.h"

#include <QEventLoop>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>
#include <mutex>

namespace dv {

TaskResult runInBackground(QWidget *parent, const QString &label, const std::function<void(const ProgressCallback &)> &work,
                           QString *error)
{
    std::atomic<double> fraction{0};
    std::atomic<bool> cancel{false};
    std::mutex stepMutex;
    QString step;
    const ProgressCallback progress = [&](double f, std::string_view s) {
        fraction = f;
        {
            std::lock_guard lock(stepMutex);
            step = toQString(std::string(s));
        }
        return !cancel.load();
    };

    QProgressDialog dialog(label, QProgressDialog::tr("Cancel"), 0, 1000, parent);
    dialog.setObjectName(QStringLiteral("backgroundTaskProgress"));
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setMinimumDuration(200);
    dialog.setAutoClose(false);
    dialog.setAutoReset(false);
    QObject::connect(&dialog, &QProgressDialog::canceled, &dialog, [&] { cancel = true; });

    QFutureWatcher<TaskResult> watcher;
    QString message;
    QEventLoop loop;
    QObject::connect(&watcher, &QFutureWatcher<TaskResult>::finished, &loop, &QEventLoop::quit);
    watcher.setFuture(QtConcurrent::run([&]() -> TaskResult {
        try {
            work(progress);
            return TaskResult::Done;
        } catch (const Cancelled &) {
            return TaskResult::Cancelled;
        } catch (const Error &e) {
            message = toQString(e.what());
            return TaskResult::Failed;
        } catch (const std::exception &e) {
            message = toQString(e.what());
            return TaskResult::Failed;
        }
    }));
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &dialog, [&] {
        if (dialog.wasCanceled())
            cancel = true;
        dialog.setValue(int(fraction.load() * 1000));
        std::lock_guard lock(stepMutex);
        if (!step.isEmpty())
            dialog.setLabelText(label + QLatin1Char('\n') + step);
    });
    poll.start(50);
    // A cancel that came before the first poll still counts.
    QTimer::singleShot(0, &dialog, [&] {
        if (dialog.wasCanceled())
            cancel = true;
    });
    if (!watcher.isFinished())
        loop.exec();
    poll.stop();
    dialog.close();
    const TaskResult result = watcher.result();
    if (error)
        *error = message;
    return result;
}

} // namespace dv
