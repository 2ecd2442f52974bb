#include "recentfiles.h"

#include <QDir>
#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace dv {

namespace {
const QString kKey = QStringLiteral("recentProjects");
}

RecentFiles::RecentFiles(QMenu *menu, QObject *parent)
    : QObject(parent)
    , mMenu(menu)
{
    rebuild();
}

QStringList RecentFiles::files() const
{
    return QSettings().value(kKey).toStringList();
}

void RecentFiles::add(const QString &path)
{
    const QString abs = QFileInfo(path).absoluteFilePath();
    QStringList list = files();
    list.removeAll(abs);
    list.prepend(abs);
    while (list.size() > kMaximum)
        list.removeLast();
    QSettings().setValue(kKey, list);
    rebuild();
}

void RecentFiles::rebuild()
{
    mMenu->clear();
    const QStringList list = files();
    int n = 0;
    for (const QString &path : list) {
        if (!QFileInfo::exists(path))
            continue;
        ++n;
        const QString text = n < 10 ? QStringLiteral("&%1 %2").arg(n).arg(QDir::toNativeSeparators(path))
                                    : QDir::toNativeSeparators(path);
        QAction *a = mMenu->addAction(text);
        connect(a, &QAction::triggered, this, [this, path] { emit openRequested(path); });
    }
    if (n == 0) {
        mMenu->addAction(tr("No recent projects"))->setEnabled(false);
        return;
    }
    mMenu->addSeparator();
    connect(mMenu->addAction(tr("&Clear List")), &QAction::triggered, this, [this] {
        QSettings().remove(kKey);
        rebuild();
    });
}

} // namespace dv
