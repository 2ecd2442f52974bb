#pragma once
// The Visemes editor's statistics, live on the current model: the shown viseme's
// phone-string histogram, one phone's spread over the visemes (the paper's figure 6) and
// how many phones a gesture spans (figure 7). Each is a page for the editor's tabs;
// clicking a viseme's bar in the spread asks to show that viseme.

#include <QObject>
#include <QString>

#include <functional>

class QComboBox;
class QLabel;
class QWidget;

namespace dv {

class BarChart;

namespace visemes {
class VisemeModel;
}

class VisemeCharts : public QObject
{
    Q_OBJECT

public:
    // `title(v)` is how the editor names viseme v ("V12", or its name).
    VisemeCharts(std::function<QString(int)> title, QObject *parent = nullptr);
    ~VisemeCharts() override;

    // The pages (owned by whoever they are added to).
    QWidget *phoneStringsPage() const { return mStringsPage; }
    QWidget *spreadPage() const { return mSpreadPage; }
    QWidget *phonesPerGesturePage() const { return mPerGesturePage; }

    // Redraws everything from `model` (null: nothing), with viseme `shown` (-1: none).
    void setModel(const visemes::VisemeModel *model, int shown);
    // Only the shown viseme changed.
    void setShownViseme(int shown);

    BarChart *phoneStringChart() const { return mStrings; }
    BarChart *spreadChart() const { return mSpread; }
    BarChart *phonesPerGestureChart() const { return mPerGesture; }
    QComboBox *spreadPhone() const { return mPhone; }
    QLabel *spreadSummary() const { return mSpreadSummary; }
    QLabel *phonesPerGestureSummary() const { return mPerGestureSummary; }
    // The visemes of the spread chart's bars, in order.
    const std::vector<int> &spreadVisemes() const { return mSpreadVisemes; }

signals:
    void visemeClicked(int viseme);

private:
    void fillStrings();
    void fillSpread();
    void fillPerGesture();

    std::function<QString(int)> mTitle;
    const visemes::VisemeModel *mModel = nullptr;
    int mShown = -1;
    QWidget *mStringsPage;
    QLabel *mStringsSummary;
    BarChart *mStrings;
    QWidget *mSpreadPage;
    QComboBox *mPhone;
    QLabel *mSpreadSummary;
    BarChart *mSpread;
    std::vector<int> mSpreadVisemes;
    QWidget *mPerGesturePage;
    QLabel *mPerGestureSummary;
    BarChart *mPerGesture;
};

} // namespace dv
