#pragma once
// The operator console's main window. GUI thread only.
#include <QMainWindow>

namespace sitewalk::gui {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace sitewalk::gui
