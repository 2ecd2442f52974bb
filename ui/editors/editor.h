#pragma once
// Editor: one kind of work in the studio (corpus, labelling, and later landmarks, model,
// visemes, rig & curves, animate). Like Tiled's editors, each brings its own central
// widget, toolbars and docks; the main window only shows the active one's.

#include <QList>
#include <QObject>
#include <QPointer>
#include <QString>

class QAction;
class QDockWidget;
class QToolBar;
class QWidget;

namespace dv {

class ProjectDocument;

class Editor : public QObject
{
    Q_OBJECT

public:
    explicit Editor(QObject *parent = nullptr);
    ~Editor() override;

    // Stable id for settings ("corpus"), and the name shown to people (translated).
    virtual QString id() const = 0;
    virtual QString name() const = 0;

    virtual QWidget *widget() const = 0;
    virtual QList<QToolBar *> toolBars() const { return {}; }
    virtual QList<QDockWidget *> dockWidgets() const { return {}; }
    // Actions the editor adds to the File menu (Import..., Export...), which work whichever
    // editor is showing; the editor enables them and shows itself when they need it.
    virtual QList<QAction *> fileActions() const { return {}; }

    // The document to work on; null when no project is open. The editor does not own it.
    virtual void setDocument(ProjectDocument *document) = 0;

    // Called when the editor becomes the visible one, or stops being it.
    virtual void activate() { }
    virtual void deactivate() { }

    // Plays the current utterance from its start, if the editor plays media (dvstudio
    // --play); false when it does not.
    virtual bool play() { return false; }

protected:
    // Widgets the editor made and hands to the main window (which reparents and deletes
    // them); the ones still around when the editor goes are deleted with it.
    void keepWidgets(const QList<QWidget *> &widgets);

signals:
    // Asks the main window to switch to another editor (by id).
    void switchRequested(const QString &editorId);
    void statusMessage(const QString &text);

private:
    QList<QPointer<QWidget>> mWidgets;
};

} // namespace dv
