// A label-format plugin that claims version 0.9 of the interface: the plugin manager must
// refuse it without instantiating it.

#include "dv/plugin/labelformatplugin.h"

#include <QObject>

class OldPlugin : public QObject, public dv::LabelFormatPlugin
{
    Q_OBJECT
    Q_PLUGIN_METADATA(IID "org.dvstudio.LabelFormat/0.9" FILE "oldplugin.json")
    Q_INTERFACES(dv::LabelFormatPlugin)

public:
    QString formatId() const override { return QStringLiteral("old"); }
    QString formatName() const override { return QStringLiteral("Old"); }
    QStringList extensions() const override { return {QStringLiteral("old")}; }
    bool canRead() const override { return false; }
    bool canWrite() const override { return false; }
    bool read(const QString &, dv::TierSet *) override { return false; }
    bool write(const QString &, const dv::TierSet &, const dv::LabelWriteContext &) override { return false; }
    QString errorString() const override { return QStringLiteral("refused plugins are never asked"); }
};

#include "oldplugin.moc"
