#include "app/gui/link_factory.hpp"

#include <cstdlib>

#include "robot/go2/go2_dds_link.hpp"
#include "robot/sim/scene_loader.hpp"
#include "robot/sim/sim_link.hpp"

namespace sitewalk::gui {

std::unique_ptr<robot::RobotLink> makeRobotLink(const StartChoice& choice) {
    if (choice.kind == StartChoice::Kind::Go2) {
        robot::go2::Go2Settings s;
        s.network_interface = choice.go2_interface.toStdString();
        s.domain_id = choice.go2_domain;
        if (!choice.go2_lidar_topic.isEmpty()) s.lidar_topic = choice.go2_lidar_topic.toStdString();
        return std::make_unique<robot::go2::Go2DdsLink>(s);
    }
    auto scene = std::make_shared<const robot::sim::Scene>(
        robot::sim::loadSceneByName(choice.scene.isEmpty() ? "A" : choice.scene.toStdString()));
    robot::sim::SimConfig cfg;
    const char* display = std::getenv("DISPLAY");
    cfg.camera = display && *display;  // the simulated camera renders with VTK (needs X)
    cfg.camera_config.width = 640;
    cfg.camera_config.height = 360;
    return std::make_unique<robot::sim::SimLink>(scene, cfg, robot::sim::SimLink::Clock::RealTime);
}

QStringList simulatorScenes() {
    QStringList out;
    try {
        for (const auto& s : robot::sim::shippedScenes()) out << QString::fromStdString(s);
    } catch (const std::exception&) {
    }
    return out;
}

}  // namespace sitewalk::gui
