#pragma once
// Measures how late the GUI thread's event loop runs a periodic timer: the worst lateness
// is how long the GUI was stalled. Used by tests and shown in Help ▸ Diagnostics.
#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace sitewalk::gui {

class LatencyProbe : public QObject {
    Q_OBJECT
public:
    explicit LatencyProbe(int period_ms = 10, QObject* parent = nullptr);

    void start();
    void stop();
    void reset();
    double worstMs() const { return worst_ms_; }
    double meanMs() const { return samples_ ? total_ms_ / samples_ : 0.0; }
    int samples() const { return samples_; }

private:
    void tick();

    QTimer timer_;
    QElapsedTimer clock_;
    qint64 last_ns_ = 0;
    int period_ms_;
    double worst_ms_ = 0, total_ms_ = 0;
    int samples_ = 0;
};

}  // namespace sitewalk::gui
