#pragma once
// File ▸ Record for Foxglove: a checkable entry that records the live walk as MCAP
// (LiveRuntime::startFoxgloveRecording) into a file the operator picks, until unchecked.
// Problems and what the file holds come back as plain sentences. GUI thread only.
#include <QAction>

namespace sitewalk::runtime {
class LiveRuntime;
}

namespace sitewalk::gui {

class FoxgloveRecordAction : public QAction {
    Q_OBJECT
public:
    FoxgloveRecordAction(runtime::LiveRuntime* live, QWidget* dialog_parent);

    // Starts recording into `file` without asking (tests); false (and message()) when it cannot.
    bool startTo(const QString& file);
    // Finishes the file; false when none was recording.
    bool stop();

signals:
    void message(const QString& text);

private:
    void toggle(bool on);
    void retranslate();
    bool event(QEvent* e) override;

    runtime::LiveRuntime* live_;
    QWidget* dialog_parent_;
    QString file_;
};

}  // namespace sitewalk::gui
