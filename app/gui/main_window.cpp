#include "app/gui/main_window.hpp"

#include <QLabel>
#include <QStatusBar>

namespace sitewalk::gui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setWindowTitle(tr("SiteWalk"));
    auto* label = new QLabel(tr("SiteWalk operator console"), this);
    label->setAlignment(Qt::AlignCenter);
    setCentralWidget(label);
    statusBar()->showMessage(tr("Simulated site"));
    resize(1280, 800);
}

}  // namespace sitewalk::gui
