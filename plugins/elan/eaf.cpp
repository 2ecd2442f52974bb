#include "eaf.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>
#include <QHash>
#include <QList>
#include <QMimeDatabase>
#include <QUrl>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>

#include <algorithm>
#include <cmath>
#include <optional>

namespace dv::eaf {

namespace {

struct Tr
{
    Q_DECLARE_TR_FUNCTIONS(dv::ElanPlugin)
};

struct Slot
{
    std::optional<qint64> ms;
    int order = 0;
};

struct Annotation
{
    QString id;
    QString slot1, slot2; // alignable
    QString ref; // reference annotation: the parent's id
    QString previous; // symbolic subdivision chain
    QString value;
    qint64 line = 0;
};

struct EafTier
{
    QString id;
    QString parent;
    qint64 line = 0;
    QList<Annotation> annotations;
};

class Reader
{
public:
    Reader(const QByteArray &xml, const QString &fileName)
        : mXml(xml)
        , mFile(fileName)
    { }

    bool read(TierSet *out, QString *error)
    {
        if (!readDocument()) {
            *error = mError;
            return false;
        }
        if (!resolveSlots() || !build(out)) {
            *error = mError;
            return false;
        }
        return true;
    }

private:
    bool fail(qint64 line, const QString &message)
    {
        mError = QStringLiteral("%1:%2: %3").arg(mFile).arg(line).arg(message);
        return false;
    }

    bool readDocument()
    {
        if (!mXml.readNextStartElement()) {
            if (mXml.hasError())
                return fail(mXml.lineNumber(), Tr::tr("not well-formed XML: %1").arg(mXml.errorString()));
            return fail(1, Tr::tr("the file is empty"));
        }
        if (mXml.name() != QLatin1String("ANNOTATION_DOCUMENT"))
            return fail(mXml.lineNumber(),
                        Tr::tr("not an ELAN document: the root element is <%1>, not <ANNOTATION_DOCUMENT>")
                            .arg(mXml.name().toString()));
        int order = 0;
        while (mXml.readNextStartElement()) {
            const auto name = mXml.name();
            if (name == QLatin1String("HEADER")) {
                const QString units = mXml.attributes().value(QLatin1String("TIME_UNITS")).toString();
                if (!units.isEmpty() && units != QLatin1String("milliseconds"))
                    return fail(mXml.lineNumber(),
                                Tr::tr("time units \"%1\" are not supported (only milliseconds)").arg(units));
                mXml.skipCurrentElement();
            } else if (name == QLatin1String("TIME_ORDER")) {
                while (mXml.readNextStartElement()) {
                    if (mXml.name() != QLatin1String("TIME_SLOT")) {
                        mXml.skipCurrentElement();
                        continue;
                    }
                    const auto attrs = mXml.attributes();
                    const QString id = attrs.value(QLatin1String("TIME_SLOT_ID")).toString();
                    if (id.isEmpty())
                        return fail(mXml.lineNumber(), Tr::tr("a TIME_SLOT without TIME_SLOT_ID"));
                    Slot slot;
                    slot.order = order++;
                    if (attrs.hasAttribute(QLatin1String("TIME_VALUE"))) {
                        bool ok = false;
                        const qint64 v = attrs.value(QLatin1String("TIME_VALUE")).toLongLong(&ok);
                        if (!ok || v < 0)
                            return fail(mXml.lineNumber(),
                                        Tr::tr("TIME_VALUE \"%1\" of time slot %2 is not a whole "
                                               "number of milliseconds")
                                            .arg(attrs.value(QLatin1String("TIME_VALUE")).toString(), id));
                        slot.ms = v;
                    }
                    mSlots.insert(id, slot);
                    mXml.skipCurrentElement();
                }
            } else if (name == QLatin1String("TIER")) {
                if (!readTier())
                    return false;
            } else {
                mXml.skipCurrentElement();
            }
        }
        if (mXml.hasError())
            return fail(mXml.lineNumber(), Tr::tr("not well-formed XML: %1").arg(mXml.errorString()));
        return true;
    }

    bool readTier()
    {
        EafTier tier;
        tier.line = mXml.lineNumber();
        tier.id = mXml.attributes().value(QLatin1String("TIER_ID")).toString();
        tier.parent = mXml.attributes().value(QLatin1String("PARENT_REF")).toString();
        if (tier.id.isEmpty())
            return fail(tier.line, Tr::tr("a TIER without TIER_ID"));
        while (mXml.readNextStartElement()) {
            if (mXml.name() != QLatin1String("ANNOTATION")) {
                mXml.skipCurrentElement();
                continue;
            }
            while (mXml.readNextStartElement()) {
                Annotation a;
                a.line = mXml.lineNumber();
                const auto attrs = mXml.attributes();
                a.id = attrs.value(QLatin1String("ANNOTATION_ID")).toString();
                if (mXml.name() == QLatin1String("ALIGNABLE_ANNOTATION")) {
                    a.slot1 = attrs.value(QLatin1String("TIME_SLOT_REF1")).toString();
                    a.slot2 = attrs.value(QLatin1String("TIME_SLOT_REF2")).toString();
                    if (a.slot1.isEmpty() || a.slot2.isEmpty())
                        return fail(a.line, Tr::tr("annotation %1 lacks TIME_SLOT_REF1 or TIME_SLOT_REF2").arg(a.id));
                } else if (mXml.name() == QLatin1String("REF_ANNOTATION")) {
                    a.ref = attrs.value(QLatin1String("ANNOTATION_REF")).toString();
                    a.previous = attrs.value(QLatin1String("PREVIOUS_ANNOTATION")).toString();
                    if (a.ref.isEmpty())
                        return fail(a.line, Tr::tr("reference annotation %1 lacks ANNOTATION_REF").arg(a.id));
                } else {
                    mXml.skipCurrentElement();
                    continue;
                }
                while (mXml.readNextStartElement()) {
                    if (mXml.name() == QLatin1String("ANNOTATION_VALUE"))
                        a.value = mXml.readElementText();
                    else
                        mXml.skipCurrentElement();
                }
                tier.annotations << a;
            }
        }
        if (mXml.hasError())
            return fail(mXml.lineNumber(), Tr::tr("not well-formed XML: %1").arg(mXml.errorString()));
        mTiers << tier;
        return true;
    }

    // Unaligned time slots get times interpolated between their aligned neighbours, as
    // ELAN displays them.
    bool resolveSlots()
    {
        QList<QString> ids = mSlots.keys();
        std::sort(ids.begin(), ids.end(),
                  [&](const QString &a, const QString &b) { return mSlots[a].order < mSlots[b].order; });
        for (int i = 0; i < ids.size(); ++i) {
            if (mSlots[ids[i]].ms)
                continue;
            int lo = i - 1, hi = i + 1;
            while (lo >= 0 && !mSlots[ids[lo]].ms)
                --lo;
            while (hi < ids.size() && !mSlots[ids[hi]].ms)
                ++hi;
            const qint64 a = lo >= 0 ? *mSlots[ids[lo]].ms : 0;
            if (hi >= ids.size()) {
                mSlots[ids[i]].ms = a;
                continue;
            }
            const qint64 b = *mSlots[ids[hi]].ms;
            const double f = double(i - lo) / double(hi - lo);
            mSlots[ids[i]].ms = qint64(std::llround(double(a) + f * double(b - a)));
        }
        return true;
    }

    bool spanOf(const QString &annotationId, qint64 *start, qint64 *end, qint64 line, int depth = 0)
    {
        if (depth > 32)
            return fail(line, Tr::tr("annotation references form a cycle at %1").arg(annotationId));
        const auto it = mAnnotationIndex.constFind(annotationId);
        if (it == mAnnotationIndex.cend())
            return fail(line, Tr::tr("reference to annotation %1, which does not exist").arg(annotationId));
        const Annotation &a = *it.value();
        if (a.ref.isEmpty()) {
            const auto s1 = mSlots.constFind(a.slot1);
            const auto s2 = mSlots.constFind(a.slot2);
            if (s1 == mSlots.cend())
                return fail(a.line,
                            Tr::tr("annotation %1 refers to time slot %2, which does not exist").arg(a.id, a.slot1));
            if (s2 == mSlots.cend())
                return fail(a.line,
                            Tr::tr("annotation %1 refers to time slot %2, which does not exist").arg(a.id, a.slot2));
            *start = *s1->ms;
            *end = *s2->ms;
            return true;
        }
        return spanOf(a.ref, start, end, a.line, depth + 1);
    }

    bool build(TierSet *out)
    {
        for (const EafTier &t : std::as_const(mTiers)) {
            for (const Annotation &a : t.annotations)
                mAnnotationIndex.insert(a.id, &a);
        }
        qint64 maxEnd = 0;
        for (const auto &s : std::as_const(mSlots))
            maxEnd = std::max(maxEnd, s.ms.value_or(0));
        TierSet set;
        set.xmin = 0;
        set.xmax = double(maxEnd) / 1000.0;
        for (const EafTier &t : std::as_const(mTiers)) {
            struct Span
            {
                qint64 start, end;
                QString value;
                qint64 line;
            };
            QList<Span> spans;
            // Symbolic subdivisions: several annotations share one parent; they divide its
            // span equally, in order.
            QHash<QString, QList<const Annotation *>> children;
            for (const Annotation &a : t.annotations) {
                if (!a.ref.isEmpty())
                    children[a.ref] << &a;
            }
            for (const Annotation &a : t.annotations) {
                qint64 s = 0, e = 0;
                if (!spanOf(a.id, &s, &e, a.line))
                    return false;
                if (!a.ref.isEmpty()) {
                    const auto &siblings = children[a.ref];
                    if (siblings.size() > 1) {
                        const int k = int(siblings.indexOf(&a));
                        const double step = double(e - s) / double(siblings.size());
                        const qint64 ns = s + qint64(std::llround(step * k));
                        const qint64 ne = k + 1 == siblings.size() ? e : s + qint64(std::llround(step * (k + 1)));
                        s = ns;
                        e = ne;
                    }
                }
                if (e <= s)
                    return fail(a.line,
                                Tr::tr("annotation %1 on tier \"%2\" ends (%3 ms) before or where it starts (%4 ms)")
                                    .arg(a.id, t.id)
                                    .arg(e)
                                    .arg(s));
                spans << Span{s, e, a.value, a.line};
            }
            std::stable_sort(spans.begin(), spans.end(),
                             [](const Span &x, const Span &y) { return x.start < y.start; });
            std::vector<Interval> intervals;
            qint64 previousEnd = 0;
            for (const Span &sp : std::as_const(spans)) {
                if (sp.start < previousEnd)
                    return fail(sp.line, Tr::tr("annotations on tier \"%1\" overlap at %2 ms").arg(t.id).arg(sp.start));
                previousEnd = sp.end;
                intervals.push_back({double(sp.start) / 1000.0, double(sp.end) / 1000.0, sp.value.toStdString()});
            }
            Tier tier = Tier::intervalTier(t.id.toStdString(), 0, set.xmax);
            tier.intervals = fillGaps(std::move(intervals), 0, set.xmax);
            set.tiers.push_back(std::move(tier));
        }
        *out = std::move(set);
        return true;
    }

    QXmlStreamReader mXml;
    QString mFile;
    QString mError;
    QHash<QString, Slot> mSlots;
    QList<EafTier> mTiers;
    QHash<QString, const Annotation *> mAnnotationIndex;
};

qint64 toMs(double seconds)
{
    return qint64(std::llround(seconds * 1000.0));
}

} // namespace

bool parse(const QByteArray &xml, const QString &fileName, TierSet *tiers, QString *error)
{
    return Reader(xml, fileName).read(tiers, error);
}

QByteArray format(const TierSet &set, const QString &mediaPath)
{
    QByteArray out;
    QXmlStreamWriter w(&out);
    w.setAutoFormatting(true);
    w.setAutoFormattingIndent(4);
    w.writeStartDocument();
    w.writeStartElement(QStringLiteral("ANNOTATION_DOCUMENT"));
    w.writeAttribute(QStringLiteral("AUTHOR"), QString());
    w.writeAttribute(QStringLiteral("DATE"), QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
    w.writeAttribute(QStringLiteral("FORMAT"), QStringLiteral("3.0"));
    w.writeAttribute(QStringLiteral("VERSION"), QStringLiteral("3.0"));
    w.writeNamespace(QStringLiteral("http://www.w3.org/2001/XMLSchema-instance"), QStringLiteral("xsi"));
    w.writeAttribute(QStringLiteral("http://www.w3.org/2001/XMLSchema-instance"),
                     QStringLiteral("noNamespaceSchemaLocation"),
                     QStringLiteral("http://www.mpi.nl/tools/elan/EAFv3.0.xsd"));

    w.writeStartElement(QStringLiteral("HEADER"));
    w.writeAttribute(QStringLiteral("MEDIA_FILE"), QString());
    w.writeAttribute(QStringLiteral("TIME_UNITS"), QStringLiteral("milliseconds"));
    if (!mediaPath.isEmpty()) {
        w.writeEmptyElement(QStringLiteral("MEDIA_DESCRIPTOR"));
        w.writeAttribute(QStringLiteral("MEDIA_URL"), QUrl::fromLocalFile(mediaPath).toString());
        w.writeAttribute(QStringLiteral("MIME_TYPE"), QMimeDatabase().mimeTypeForFile(mediaPath).name());
        w.writeAttribute(QStringLiteral("RELATIVE_MEDIA_URL"), QStringLiteral("./") + QFileInfo(mediaPath).fileName());
    }
    w.writeEndElement();

    // One time slot per distinct boundary time of each tier, in tier order.
    struct Ann
    {
        QString slot1, slot2, value;
    };
    QList<QList<Ann>> perTier;
    w.writeStartElement(QStringLiteral("TIME_ORDER"));
    int slotCount = 0;
    auto newSlot = [&](qint64 ms) {
        const QString id = QStringLiteral("ts%1").arg(++slotCount);
        w.writeEmptyElement(QStringLiteral("TIME_SLOT"));
        w.writeAttribute(QStringLiteral("TIME_SLOT_ID"), id);
        w.writeAttribute(QStringLiteral("TIME_VALUE"), QString::number(ms));
        return id;
    };
    for (const Tier &t : set.tiers) {
        QList<Ann> anns;
        if (t.isInterval()) {
            for (const Interval &iv : t.intervals) {
                if (iv.label.empty())
                    continue;
                const QString a = newSlot(toMs(iv.start));
                const QString b = newSlot(toMs(iv.end));
                anns << Ann{a, b, QString::fromStdString(iv.label)};
            }
        } else {
            for (const Point &p : t.points) {
                const QString a = newSlot(toMs(p.time));
                const QString b = newSlot(toMs(p.time) + 1);
                anns << Ann{a, b, QString::fromStdString(p.mark)};
            }
        }
        perTier << anns;
    }
    w.writeEndElement();

    int annotationCount = 0;
    for (std::size_t i = 0; i < set.tiers.size(); ++i) {
        w.writeStartElement(QStringLiteral("TIER"));
        w.writeAttribute(QStringLiteral("LINGUISTIC_TYPE_REF"), QStringLiteral("default-lt"));
        w.writeAttribute(QStringLiteral("TIER_ID"), QString::fromStdString(set.tiers[i].name));
        for (const Ann &a : std::as_const(perTier[qsizetype(i)])) {
            w.writeStartElement(QStringLiteral("ANNOTATION"));
            w.writeStartElement(QStringLiteral("ALIGNABLE_ANNOTATION"));
            w.writeAttribute(QStringLiteral("ANNOTATION_ID"), QStringLiteral("a%1").arg(++annotationCount));
            w.writeAttribute(QStringLiteral("TIME_SLOT_REF1"), a.slot1);
            w.writeAttribute(QStringLiteral("TIME_SLOT_REF2"), a.slot2);
            w.writeTextElement(QStringLiteral("ANNOTATION_VALUE"), a.value);
            w.writeEndElement();
            w.writeEndElement();
        }
        w.writeEndElement();
    }
    w.writeEmptyElement(QStringLiteral("LINGUISTIC_TYPE"));
    w.writeAttribute(QStringLiteral("GRAPHIC_REFERENCES"), QStringLiteral("false"));
    w.writeAttribute(QStringLiteral("LINGUISTIC_TYPE_ID"), QStringLiteral("default-lt"));
    w.writeAttribute(QStringLiteral("TIME_ALIGNABLE"), QStringLiteral("true"));
    w.writeEmptyElement(QStringLiteral("CONSTRAINT"));
    w.writeAttribute(
        QStringLiteral("DESCRIPTION"),
        QStringLiteral(
            "Time subdivision of parent annotation's time interval, no time gaps allowed within this interval"));
    w.writeAttribute(QStringLiteral("STEREOTYPE"), QStringLiteral("Time_Subdivision"));
    w.writeEndElement();
    w.writeEndDocument();
    return out;
}

} // namespace dv::eaf
