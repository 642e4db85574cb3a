#pragma once
// The navigation stack as a simulator MotionDriver: a drop-in for robot::sim::RouteFollower
// in SimMission. It plans on the scene's ground-truth occupancy (SLAM is not in this loop),
// follows with the regulated pure-pursuit controller, runs the route's dwell as pauses and
// fails with the executor's message when a waypoint cannot be reached.
#include <string>

#include "core/nav/costmap.hpp"
#include "core/nav/mission_executor.hpp"
#include "robot/sim/motion_driver.hpp"
#include "robot/sim/scene.hpp"

namespace sitewalk::cli {

class NavMotionDriver : public robot::sim::MotionDriver {
public:
    explicit NavMotionDriver(const robot::sim::Scene& scene, core::nav::ExecutorConfig config = {});

    robot::VelocityCommand update(const Input& in) override;
    bool finished() const override;
    double progress() const override;
    std::string status() const override;
    const core::nav::MissionExecutor& executor() const { return exec_; }
    // The scene's route as a mission: `face` keeps the heading, dwell becomes a pause.
    static core::nav::Mission routeMission(const robot::sim::Scene& scene);

private:
    core::nav::Costmap2D global_;
    core::nav::MissionExecutor exec_;
    int reached_ = 0;
    std::string last_event_;
};

}  // namespace sitewalk::cli
