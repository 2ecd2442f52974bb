#pragma once
// Shows an instance of the appearance model (its shape and texture) for the mode explorer.

#include <QImage>
#include <QWidget>

namespace dv {

class ModelView : public QWidget
{
    Q_OBJECT

public:
    explicit ModelView(QWidget *parent = nullptr);
    void setImage(const QImage &image);
    const QImage &image() const { return mImage; }
    void setPlaceholder(const QString &text);
    QSize sizeHint() const override { return {400, 300}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    QImage mImage;
    QString mPlaceholder;
};

} // namespace dv
