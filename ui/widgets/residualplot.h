#pragma once
// A strip chart of the tracking residual of every frame of an utterance, under the video:
// flagged frames in red, annotated frames marked, the current frame as a line. Clicking
// goes to a frame.

#include <QWidget>

#include <vector>

namespace dv {

class ResidualPlot : public QWidget
{
    Q_OBJECT

public:
    explicit ResidualPlot(QWidget *parent = nullptr);

    // One entry per frame; empty: the utterance is not tracked.
    void setResiduals(std::vector<double> residuals, std::vector<bool> flagged, std::vector<bool> annotated,
                      double threshold);
    void setCurrentFrame(qint64 frame);
    qint64 frameAt(int x) const;
    int xOf(qint64 frame) const;

    QSize sizeHint() const override { return {600, 96}; }
    QSize minimumSizeHint() const override { return {200, 72}; }

signals:
    void frameClicked(qint64 frame);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;

private:
    std::vector<double> mResiduals;
    std::vector<bool> mFlagged;
    std::vector<bool> mAnnotated;
    double mThreshold = 0;
    qint64 mCurrent = 0;
};

} // namespace dv
