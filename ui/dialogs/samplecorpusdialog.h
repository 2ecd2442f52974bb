#pragma once
// "New Project from Sample Corpus": where to put the project, how many sentences, which
// seed, which frame size. The corpus it makes is synthetic, and the dialog says so.

#include <QDialog>

class QComboBox;
class QLineEdit;
class QSpinBox;

namespace dv {

class SampleCorpusDialog : public QDialog
{
    Q_OBJECT

public:
    explicit SampleCorpusDialog(QWidget *parent = nullptr);

    QString projectPath() const;
    void setProjectPath(const QString &path);
    int sentences() const;
    void setSentences(int n);
    quint64 seed() const;
    QSize frameSize() const;

private:
    void browse();

    QLineEdit *mPath;
    QSpinBox *mSentences;
    QSpinBox *mSeed;
    QComboBox *mSize;
};

} // namespace dv
