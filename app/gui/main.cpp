// sitewalk: the operator console. Builds the objects and wires them; nothing else.
#include <QApplication>
#include <QCommandLineParser>

#include "app/gui/main_window.hpp"
#include "app/version.hpp"

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setApplicationName("sitewalk");
    QApplication::setOrganizationName("SiteWalk");
    QApplication::setApplicationVersion(QString("%1 (%2)").arg(sitewalk::app::kVersion, sitewalk::app::kGitHash));

    QCommandLineParser parser;
    parser.setApplicationDescription("SiteWalk operator console: construction-site safety inspection with a Unitree Go2.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.process(app);

    sitewalk::gui::MainWindow window;
    window.show();
    return app.exec();
}
