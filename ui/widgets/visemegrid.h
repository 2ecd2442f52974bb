#pragma once
// The cluster browser's grid: one cell per viseme, each an animated thumbnail of its
// median gesture (the frames of c(t) drawn through the appearance model, looping), with
// its name and member count under it. Click selects a viseme, Ctrl+click adds or removes
// one (merging takes two), the arrow keys move the selection; double-click or Enter
// activates (shows its members).
//
// The animation steps on a timer while the grid is visible; tests and screenshots set the
// frame with setTick() instead and never wait for it.

#include <QImage>
#include <QList>
#include <QWidget>

#include <vector>

class QTimer;

namespace dv {

class VisemeGrid : public QWidget
{
    Q_OBJECT

public:
    struct Cell
    {
        int viseme = -1; // the model's index
        QString title; // "V12" or the name
        QString caption; // "34 gestures"
        std::vector<QImage> frames; // the median gesture, frame by frame; empty: none
    };

    explicit VisemeGrid(QWidget *parent = nullptr);

    // Replaces the cells, keeping the selection of visemes that are still there.
    void setCells(std::vector<Cell> cells);
    const std::vector<Cell> &cells() const { return mCells; }
    // Replaces one viseme's cell in place (after an edit), if it is shown.
    void updateCell(const Cell &cell);

    // Selected visemes, in the order they were selected.
    const QList<int> &selection() const { return mSelection; }
    void setSelection(const QList<int> &visemes);
    // Where viseme v's cell is, in widget pixels; null when it is not shown.
    QRect cellRect(int viseme) const;

    // The animation frame: each cell shows frame tick % its frame count.
    int tick() const { return mTick; }
    void setTick(int tick);
    void setAnimating(bool on);

    QSize cellSize() const;
    QSize sizeHint() const override;
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;

signals:
    void selectionChanged();
    void activated(int viseme);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void showEvent(QShowEvent *event) override;
    void hideEvent(QHideEvent *event) override;

private:
    int columns(int width) const;
    int cellAt(const QPoint &pos) const; // index into mCells, or -1

    std::vector<Cell> mCells;
    QList<int> mSelection;
    int mTick = 0;
    bool mAnimating = true;
    QTimer *mTimer;
};

} // namespace dv
