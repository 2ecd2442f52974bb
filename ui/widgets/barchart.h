#pragma once
// A plain bar chart for the Visemes editor's statistics: vertical bars over categories
// (a phone's spread over the visemes, figure 6; the phones a gesture spans, figure 7) or
// horizontal bars with their labels and values (a viseme's phone-string histogram).
// Labels that do not fit are thinned out (vertical) or elided (horizontal); clicking a
// bar says which.

#include <QColor>
#include <QString>
#include <QWidget>

#include <vector>

namespace dv {

class BarChart : public QWidget
{
    Q_OBJECT

public:
    struct Bar
    {
        QString label;
        double value = 0;
        QString valueText; // drawn at the bar (horizontal charts); empty: the value
        bool highlighted = false;
    };

    explicit BarChart(Qt::Orientation orientation, QWidget *parent = nullptr);

    void setBars(std::vector<Bar> bars);
    const std::vector<Bar> &bars() const { return mBars; }
    // The caption of the value axis and of the categories (vertical charts).
    void setAxisTitles(const QString &categories, const QString &values);
    void setPlaceholder(const QString &text);
    // Where bar i is drawn, in widget pixels.
    QRectF barRect(int i) const;

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

signals:
    void barClicked(int index);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;

private:
    QRectF plotRect() const;
    double maxValue() const;
    int labelWidth() const; // horizontal charts: the label column

    Qt::Orientation mOrientation;
    std::vector<Bar> mBars;
    QString mCategoryTitle, mValueTitle, mPlaceholder;
};

} // namespace dv
