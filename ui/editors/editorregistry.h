#pragma once
// The studio's editors, made by the main window in this order (the mode bar and Ctrl+1,
// Ctrl+2, ...). Adding an editor is one line in editorregistry.cpp; the main window knows
// editors only through Editor.

#include <vector>

class QObject;

namespace dv {

class Editor;
class LabelIO;
class PluginManager;

// What an editor may use when it is made.
struct EditorContext
{
    LabelIO *labelIO = nullptr; // label file formats, built in and from plugins
    PluginManager *plugins = nullptr;
    QObject *parent = nullptr; // owns the editor
};

using EditorFactory = Editor *(*)(const EditorContext &context);

const std::vector<EditorFactory> &editorFactories();

} // namespace dv
