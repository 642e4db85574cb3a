#pragma once
// "Where do we inspect today?": the simulator (scene picker, the default), a Go2 on the
// network, a past inspection, a video file, or a camera on this laptop. GUI thread only.
#include <QDialog>
#include <QString>
#include <QStringList>

#include "app/gui/app_settings.hpp"

class QButtonGroup;
class QComboBox;
class QDialogButtonBox;
class QLabel;
class QPushButton;
class QLineEdit;
class QRadioButton;
class QSpinBox;
class QStackedWidget;

namespace sitewalk::gui {

struct StartChoice {
    enum class Kind { Simulator, Go2, PastInspection, Video, Camera };
    Kind kind = Kind::Simulator;
    QString scene = QStringLiteral("A");
    QString go2_interface, go2_lidar_topic;
    int go2_domain = 0;
    QString path;  // inspection folder or video file
};

class StartDialog : public QDialog {
    Q_OBJECT
public:
    // `scenes`: scene ids to offer; `camera_available`: Qt Multimedia found a camera.
    StartDialog(const AppSettings& settings, QStringList scenes, bool camera_available,
                QWidget* parent = nullptr);

    StartChoice choice() const;
    void setChoice(const StartChoice& c);  // for tests and "open recent"
    // The scene picker's words for a scene id ("A" → what scene A holds); unknown ids as they are.
    static QString sceneTitle(const QString& id);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void browse();
    void updatePage();

    QButtonGroup* kinds_;
    QRadioButton *sim_, *go2_, *past_, *video_, *camera_;
    QStackedWidget* pages_;
    QComboBox* scene_;
    QLineEdit *iface_, *topic_, *path_;
    QSpinBox* domain_;
    QLabel *scene_label_, *iface_label_, *domain_label_, *topic_label_, *path_label_, *camera_label_, *intro_;
    QPushButton* browse_;
    QDialogButtonBox* buttons_;
    bool camera_available_ = false;
};

}  // namespace sitewalk::gui
