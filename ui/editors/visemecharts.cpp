#include "visemecharts.h"

#include "dv/plugin/qtconvert.h"
#include "dv/visemes/visememodel.h"
#include "widgets/barchart.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QVBoxLayout>

#include <algorithm>
#include <map>

namespace dv {

namespace {
// The phone-string histogram shows this many strings; the rest are counted in its summary.
constexpr std::size_t kShownStrings = 30;

QString phoneString(const std::vector<std::string> &phones)
{
    QStringList out;
    for (const std::string &p : phones)
        out << toQString(p);
    return out.join(QLatin1Char(' '));
}

QLabel *summaryLabel()
{
    auto *l = new QLabel;
    l->setWordWrap(true);
    l->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return l;
}
} // namespace

VisemeCharts::VisemeCharts(std::function<QString(int)> title, QObject *parent)
    : QObject(parent)
    , mTitle(std::move(title))
    , mStringsPage(new QWidget)
    , mStringsSummary(summaryLabel())
    , mStrings(new BarChart(Qt::Horizontal))
    , mSpreadPage(new QWidget)
    , mPhone(new QComboBox)
    , mSpreadSummary(summaryLabel())
    , mSpread(new BarChart(Qt::Vertical))
    , mPerGesturePage(new QWidget)
    , mPerGestureSummary(summaryLabel())
    , mPerGesture(new BarChart(Qt::Vertical))
{
    auto *strings = new QVBoxLayout(mStringsPage);
    strings->addWidget(mStringsSummary);
    auto *scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setBackgroundRole(QPalette::Base);
    scroll->setAlignment(Qt::AlignTop);
    scroll->setWidget(mStrings);
    strings->addWidget(scroll, 1);
    mStrings->setPlaceholder(tr("Choose a viseme to see the phone strings of its gestures."));

    auto *spread = new QVBoxLayout(mSpreadPage);
    auto *row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Phone:")));
    mPhone->setToolTip(tr("The phone whose occurrences are counted in each viseme (the paper's figure 6 shows /sh/ "
                          "and /d/)"));
    mPhone->setMinimumContentsLength(6);
    row->addWidget(mPhone);
    row->addStretch(1);
    spread->addLayout(row);
    spread->addWidget(mSpreadSummary);
    spread->addWidget(mSpread, 1);
    mSpread->setAxisTitles(tr("viseme"), tr("gestures"));
    mSpread->setToolTip(tr("Click a bar to show that viseme"));
    connect(mPhone, &QComboBox::currentIndexChanged, this, [this] { fillSpread(); });
    connect(mSpread, &BarChart::barClicked, this, [this](int i) {
        if (i >= 0 && i < int(mSpreadVisemes.size()))
            emit visemeClicked(mSpreadVisemes[std::size_t(i)]);
    });

    auto *perGesture = new QVBoxLayout(mPerGesturePage);
    perGesture->addWidget(mPerGestureSummary);
    perGesture->addWidget(mPerGesture, 1);
    mPerGesture->setAxisTitles(tr("phones spanned by a gesture"), tr("% of gestures"));
}

VisemeCharts::~VisemeCharts() = default;

void VisemeCharts::setModel(const visemes::VisemeModel *model, int shown)
{
    mModel = model;
    mShown = shown;
    // The phone list, keeping the choice (the paper's /sh/ first when there is no choice yet).
    const QString chosen = mPhone->currentText();
    {
        const QSignalBlocker block(mPhone);
        mPhone->clear();
        if (model)
            for (const std::string &p : model->phones())
                mPhone->addItem(toQString(p));
        int i = mPhone->findText(chosen.isEmpty() ? QStringLiteral("sh") : chosen);
        mPhone->setCurrentIndex(i >= 0 ? i : 0);
    }
    fillStrings();
    fillSpread();
    fillPerGesture();
}

void VisemeCharts::setShownViseme(int shown)
{
    mShown = shown;
    fillStrings();
    fillSpread(); // its bar is highlighted
}

void VisemeCharts::fillStrings()
{
    std::vector<BarChart::Bar> bars;
    if (!mModel || mShown < 0 || mShown >= mModel->visemeCount()) {
        mStringsSummary->setText(tr("No viseme shown."));
        mStrings->setBars({});
        return;
    }
    const visemes::Viseme &v = mModel->viseme(mShown);
    const double members = double(std::max<std::size_t>(1, v.members.size()));
    for (std::size_t i = 0; i < std::min(kShownStrings, v.phoneStrings.size()); ++i) {
        const visemes::PhoneStringCount &s = v.phoneStrings[i];
        bars.push_back({phoneString(s.phones).isEmpty() ? tr("(no phones)") : phoneString(s.phones), double(s.count),
                        tr("%1 (%2%)").arg(s.count).arg(100.0 * double(s.count) / members, 0, 'f', 0), false});
    }
    QString summary = tr("<b>%1</b>: %n gesture(s) with %2 different phone strings", nullptr, int(v.members.size()))
                          .arg(mTitle(mShown).toHtmlEscaped())
                          .arg(v.phoneStrings.size());
    if (v.phoneStrings.size() > kShownStrings)
        summary += tr("; the %1 most frequent shown").arg(kShownStrings);
    mStringsSummary->setText(summary + QLatin1Char('.'));
    mStrings->setBars(std::move(bars));
}

void VisemeCharts::fillSpread()
{
    mSpreadVisemes.clear();
    if (!mModel || mPhone->currentIndex() < 0) {
        mSpreadSummary->setText(tr("No viseme model."));
        mSpread->setBars({});
        return;
    }
    const std::string phone = mPhone->currentText().toStdString();
    // Figure 6: for each viseme, how many of its gestures span the phone.
    std::vector<BarChart::Bar> bars;
    std::int64_t total = 0;
    int visemesWith = 0, best = -1;
    std::int64_t bestCount = 0;
    for (int v = 0; v < mModel->visemeCount(); ++v) {
        const visemes::Viseme &x = mModel->viseme(v);
        if (x.members.empty())
            continue;
        std::int64_t n = 0;
        for (std::int32_t g : x.members) {
            const auto &phones = mModel->gesture(std::size_t(g)).phones;
            n += std::find(phones.begin(), phones.end(), phone) != phones.end() ? 1 : 0;
        }
        total += n;
        visemesWith += n > 0 ? 1 : 0;
        if (n > bestCount) {
            bestCount = n;
            best = v;
        }
        mSpreadVisemes.push_back(v);
        bars.push_back({tr("V%1").arg(v + 1), double(n), {}, v == mShown});
    }
    const int nonEmpty = int(mSpreadVisemes.size());
    QString text = tr("/%1/ is spanned by %n gesture(s), in %2 of the %3 visemes", nullptr, int(total))
                       .arg(mPhone->currentText().toHtmlEscaped())
                       .arg(visemesWith)
                       .arg(nonEmpty);
    if (best >= 0)
        text += tr("; most of them in %1 (%2%)")
                    .arg(mTitle(best).toHtmlEscaped())
                    .arg(100.0 * double(bestCount) / double(std::max<std::int64_t>(1, total)), 0, 'f', 0);
    mSpreadSummary->setText(text + QLatin1Char('.') + QStringLiteral(" ")
                            + tr("A phone spread over many visemes looks different in different contexts (§4.5)."));
    mSpread->setBars(std::move(bars));
}

void VisemeCharts::fillPerGesture()
{
    if (!mModel || mModel->gestureCount() == 0) {
        mPerGestureSummary->setText(tr("No viseme model."));
        mPerGesture->setBars({});
        return;
    }
    // Figure 7: the share of gestures spanning 1, 2, ... phones; the tail in one bar.
    constexpr std::size_t kLast = 8;
    std::map<std::size_t, std::int64_t> counts;
    std::int64_t twoOrMore = 0;
    for (std::size_t i = 0; i < mModel->gestureCount(); ++i) {
        const std::size_t n = mModel->gesture(i).phones.size();
        ++counts[std::min(n, kLast)];
        twoOrMore += n >= 2 ? 1 : 0;
    }
    const double all = double(mModel->gestureCount());
    std::vector<BarChart::Bar> bars;
    const std::size_t top = counts.rbegin()->first;
    for (std::size_t n = counts.begin()->first; n <= top; ++n) {
        const auto it = counts.find(n);
        const double share = it == counts.end() ? 0.0 : 100.0 * double(it->second) / all;
        bars.push_back({n == kLast ? tr("%1+").arg(kLast) : QString::number(n), share, {}, n >= 2});
    }
    mPerGestureSummary->setText(tr("%1% of the %2 gestures span two or more phones (the paper: over 90%). "
                                   "Highlighted: two or more.")
                                    .arg(100.0 * double(twoOrMore) / all, 0, 'f', 0)
                                    .arg(mModel->gestureCount()));
    mPerGesture->setBars(std::move(bars));
}

} // namespace dv
