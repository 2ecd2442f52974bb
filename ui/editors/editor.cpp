#include "editor.h"

#include <QWidget>

namespace dv {

Editor::Editor(QObject *parent)
    : QObject(parent)
{ }

Editor::~Editor()
{
    for (const QPointer<QWidget> &w : std::as_const(mWidgets))
        delete w.data();
}

void Editor::keepWidgets(const QList<QWidget *> &widgets)
{
    for (QWidget *w : widgets)
        mWidgets << QPointer<QWidget>(w);
}

} // namespace dv
