#pragma once
// The phones around a gesture being played: the utterance's phone intervals in a window of
// time, those the gesture overlaps drawn strong and the others faint, the gesture's own
// span shaded, and the play head.

#include <QString>
#include <QWidget>

#include <vector>

namespace dv {

class PhoneStrip : public QWidget
{
    Q_OBJECT

public:
    struct Phone
    {
        QString label;
        double start = 0, end = 0; // seconds
        bool inGesture = false; // one of the phones the gesture spans
    };

    explicit PhoneStrip(QWidget *parent = nullptr);

    // The phones to draw, the window shown and the gesture's span (seconds).
    void setPhones(std::vector<Phone> phones, double from, double to, double gestureStart, double gestureEnd);
    void clear();
    void setPosition(double seconds);
    const std::vector<Phone> &phones() const { return mPhones; }
    // The labels of the phones the gesture spans, in time order.
    QStringList gesturePhones() const;

    QSize sizeHint() const override { return {400, 40}; }
    QSize minimumSizeHint() const override { return {120, 40}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    double xOf(double seconds) const;

    std::vector<Phone> mPhones;
    double mFrom = 0, mTo = 1, mGestureStart = 0, mGestureEnd = 0, mPosition = -1;
};

} // namespace dv
