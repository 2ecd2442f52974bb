#pragma once
// The model editor (§4.1): the AAM's build settings, building it (in the background, with
// progress and cancel), what the model holds (modes and the variance each explains), and a
// mode explorer that renders the model live as sliders move its first shape, appearance
// and combined modes over ±3 standard deviations.

#include "editor.h"

#include "dv/aam/modepictures.h"

#include <vector>

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;
class QSplitter;
class QTableWidget;

namespace dv {

class ModelView;

class ModelEditor : public Editor
{
    Q_OBJECT

public:
    explicit ModelEditor(QObject *parent = nullptr);
    ~ModelEditor() override;

    QString id() const override { return QStringLiteral("model"); }
    QString name() const override;
    QWidget *widget() const override;
    void setDocument(ProjectDocument *document) override;
    void activate() override;

    // Builds the model from the project's annotations with the settings shown.
    bool buildModel();

    ModelView *modelView() const { return mView; }
    QPushButton *buildButton() const { return mBuild; }
    QDoubleSpinBox *jawRimBox() const { return mJawRim; }
    // The status line above the modes (rich text).
    QString statusText() const;
    // The explorer's sliders (value in hundredths of a standard deviation) and what they move.
    struct ModeSlider
    {
        aam::ModeKind kind;
        int mode;
        QSlider *slider;
        QLabel *value;
    };
    const std::vector<ModeSlider> &sliders() const { return mSliders; }

private:
    void refresh();
    void renderInstance();
    void rebuildSliders();

    ProjectDocument *mDocument = nullptr;
    QSplitter *mSplitter;
    QDoubleSpinBox *mShapeVariance;
    QDoubleSpinBox *mAppearanceVariance;
    QSpinBox *mCombined;
    QSpinBox *mReference;
    QSpinBox *mLevels;
    QDoubleSpinBox *mJawRim;
    QPushButton *mBuild;
    QLabel *mStatus;
    QTableWidget *mModes;
    ModelView *mView;
    QWidget *mSliderBox;
    QPushButton *mReset;
    std::vector<ModeSlider> mSliders;
    QList<QMetaObject::Connection> mConnections;
};

} // namespace dv
