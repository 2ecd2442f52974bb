#pragma once
// The knee plot of §4.4 (figure 5): Dm (mean distance to the own viseme's median) and Dn
// (mean distance to the nearest gesture of another viseme), each scaled to 0..1 over the
// sweep, against the number of visemes k; the knee the sweep found as a dashed line and
// the k of the current model as a solid one. Clicking (or Enter on the highlighted point)
// chooses the k of the sweep nearest the pointer; Left and Right move the highlight.

#include <QWidget>

#include <vector>

namespace dv {

class KneePlot : public QWidget
{
    Q_OBJECT

public:
    struct Point
    {
        int k = 0;
        double dm = 0, dn = 0; // unscaled, for the tool tip
        double dmScaled = 0, dnScaled = 0; // 0..1
    };

    explicit KneePlot(QWidget *parent = nullptr);

    // Points in ascending k; `knee`: the sweep's knee (0: none).
    void setSweep(std::vector<Point> points, int knee);
    // The k of the model in use, marked wherever it falls in the sweep's range (0 or a k
    // outside the range: no mark).
    void setChosenK(int k);
    // Shown instead of a plot when there are no points.
    void setPlaceholder(const QString &text);
    const std::vector<Point> &points() const { return mPoints; }
    int knee() const { return mKnee; }
    int chosenK() const { return mChosen; }

    // Where point k is drawn (the Dm curve's), in widget pixels; null when k is not swept.
    QPoint pointOf(int k) const;
    // The swept k nearest widget x.
    int kAt(double x) const;

    QSize sizeHint() const override { return {520, 240}; }
    QSize minimumSizeHint() const override { return {300, 170}; }

signals:
    void kClicked(int k);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void leaveEvent(QEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;

private:
    QRectF plotRect() const;
    double xOf(double k) const;
    double yOf(double v) const;

    std::vector<Point> mPoints;
    int mKnee = 0;
    int mChosen = 0;
    int mHover = -1; // index into mPoints
    QString mPlaceholder;
};

} // namespace dv
