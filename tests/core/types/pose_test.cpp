#include <gtest/gtest.h>

#include "core/types/pose.hpp"

using namespace sitewalk::core;

TEST(Se3, ExpOfLogGivesBackThePose) {
    Pose3 T = Pose3::Identity();
    T.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(1.5, -2.0, 0.3);
    const Pose3 back = exp(log(T));
    EXPECT_TRUE(back.matrix().isApprox(T.matrix(), 1e-9));
}

TEST(Se3, SmallRotationsStayAccurate) {
    Vector6d xi;
    xi << 0.1, 0.2, 0.3, 1e-9, -2e-9, 3e-9;
    const Pose3 T = exp(xi);
    EXPECT_NEAR(T.translation().x(), 0.1, 1e-9);
    EXPECT_TRUE(log(T).isApprox(xi, 1e-6));
}

TEST(Se3, InterpolationHalfwayIsBetweenTheEnds) {
    const Pose3 a = toPose3({0, 0, 0});
    const Pose3 b = toPose3({2, 0, M_PI / 2});
    const Pose2 mid = toPose2(interpolate(a, b, 0.5));
    EXPECT_NEAR(mid.x, 1.0, 1e-9);
    EXPECT_NEAR(mid.yaw, M_PI / 4, 1e-9);
}

TEST(Se2, ComposeWithInverseIsIdentity) {
    const Pose2 p{1.0, -3.0, 2.5};
    const Pose2 id = p.compose(p.inverse());
    EXPECT_NEAR(id.x, 0, 1e-12);
    EXPECT_NEAR(id.y, 0, 1e-12);
    EXPECT_NEAR(id.yaw, 0, 1e-12);
}

TEST(Angles, WrapKeepsAnglesInHalfOpenRange) {
    EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
    EXPECT_NEAR(wrapAngle(-3 * M_PI), M_PI, 1e-12);
    EXPECT_NEAR(wrapAngle(0.5), 0.5, 1e-12);
    EXPECT_NEAR(wrapAngle(-0.5 - 2 * M_PI), -0.5, 1e-12);
}
