#include "residualplot.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace dv {

namespace {
constexpr int kLeft = 64;
constexpr int kRight = 8;
} // namespace

ResidualPlot::ResidualPlot(QWidget *parent)
    : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void ResidualPlot::setResiduals(std::vector<double> residuals, std::vector<bool> flagged, std::vector<bool> annotated,
                                double threshold)
{
    mResiduals = std::move(residuals);
    mFlagged = std::move(flagged);
    mAnnotated = std::move(annotated);
    mThreshold = threshold;
    update();
}

void ResidualPlot::setCurrentFrame(qint64 frame)
{
    mCurrent = frame;
    update();
}

int ResidualPlot::xOf(qint64 frame) const
{
    const int n = std::max<int>(1, int(mResiduals.size()) - 1);
    return kLeft + int(double(frame) / n * (width() - kLeft - kRight));
}

qint64 ResidualPlot::frameAt(int x) const
{
    const int n = std::max<int>(1, int(mResiduals.size()) - 1);
    const double f = double(x - kLeft) / std::max(1, width() - kLeft - kRight);
    return std::clamp<qint64>(qint64(std::lround(f * n)), 0, std::max<qint64>(0, qint64(mResiduals.size()) - 1));
}

void ResidualPlot::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), QColor(250, 250, 248));
    p.setPen(Qt::darkGray);
    p.drawText(QRect(4, 0, kLeft - 8, height()), Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap, tr("fit\nresidual"));
    if (mResiduals.empty()) {
        p.drawText(rect().adjusted(kLeft, 0, 0, 0), Qt::AlignCenter, tr("Not tracked yet"));
        return;
    }
    const double top = std::max({mThreshold * 1.6, *std::max_element(mResiduals.begin(), mResiduals.end()), 1e-6});
    auto y = [&](double v) { return height() - 6 - v / top * (height() - 12); };
    p.setRenderHint(QPainter::Antialiasing);
    if (mThreshold > 0) {
        p.setPen(QPen(QColor(220, 80, 60), 1, Qt::DashLine));
        p.drawLine(QPointF(kLeft, y(mThreshold)), QPointF(width() - kRight, y(mThreshold)));
    }
    QPolygonF line;
    for (std::size_t k = 0; k < mResiduals.size(); ++k)
        line << QPointF(xOf(qint64(k)), y(mResiduals[k]));
    p.setPen(QPen(QColor(60, 90, 150), 1.4));
    p.drawPolyline(line);
    for (std::size_t k = 0; k < mResiduals.size(); ++k) {
        if (k < mAnnotated.size() && mAnnotated[k]) {
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(240, 190, 40));
            p.drawEllipse(QPointF(xOf(qint64(k)), y(mResiduals[k])), 3.5, 3.5);
        }
        if (k < mFlagged.size() && mFlagged[k]) {
            p.setPen(Qt::NoPen);
            p.setBrush(QColor(220, 50, 40));
            p.drawEllipse(QPointF(xOf(qint64(k)), y(mResiduals[k])), 3, 3);
        }
    }
    p.setPen(QPen(QColor(40, 90, 200), 1.5));
    p.drawLine(xOf(mCurrent), 0, xOf(mCurrent), height());
}

void ResidualPlot::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton && !mResiduals.empty() && event->position().x() >= kLeft)
        emit frameClicked(frameAt(int(event->position().x())));
}

void ResidualPlot::mouseMoveEvent(QMouseEvent *event)
{
    if ((event->buttons() & Qt::LeftButton) && !mResiduals.empty())
        emit frameClicked(frameAt(int(event->position().x())));
}

} // namespace dv
