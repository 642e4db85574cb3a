#pragma once
// A progress bar with a label and a Cancel/Stop button for one long job at a time (video
// import, camera walk-through, export), shown in the status bar while the job runs.
// GUI thread only.
#include <QWidget>

class QLabel;
class QProgressBar;
class QPushButton;

namespace sitewalk::gui {

class JobProgress : public QWidget {
    Q_OBJECT
public:
    explicit JobProgress(QWidget* parent = nullptr);

    // Shows the bar with `text`; `button` is the cancel button's label ("Cancel", "Stop").
    void begin(const QString& text, const QString& button);
    // total 0 = unknown length (a busy bar that still shows the count).
    void setProgress(int done, int total);
    void setText(const QString& text);
    void end();
    bool active() const { return active_; }

    QProgressBar* bar() const { return bar_; }
    QPushButton* cancelButton() const { return cancel_; }
    QString text() const;

signals:
    void cancelRequested();

private:
    QLabel* label_;
    QProgressBar* bar_;
    QPushButton* cancel_;
    bool active_ = false;
};

}  // namespace sitewalk::gui
