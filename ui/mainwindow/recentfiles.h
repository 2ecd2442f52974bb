#pragma once
// The "Open Recent" list, kept in QSettings.

#include <QObject>
#include <QStringList>

class QMenu;

namespace dv {

class RecentFiles : public QObject
{
    Q_OBJECT

public:
    explicit RecentFiles(QMenu *menu, QObject *parent = nullptr);

    void add(const QString &path);
    QStringList files() const;

signals:
    void openRequested(const QString &path);

private:
    void rebuild();

    QMenu *mMenu;
    static constexpr int kMaximum = 10;
};

} // namespace dv
