#pragma once
// Object builders: each scene-file `kind` ("ladder", "worker", "forklift", ...) expands into
// coloured parts, so objects read as what they are (a ladder has rails and rungs, bricks are
// many small red blocks). Internal to the scene loader; see resources/scenes/SCENES.md.
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "robot/sim/scene.hpp"
#include "robot/sim/scene_fields.hpp"

namespace sitewalk::robot::sim {

// Collects parts in the object's local frame (x forward, y left, z up, origin on the floor
// under the object) and moves them to the world on add.
class PartSink {
public:
    PartSink(SceneObject& obj, const Eigen::Isometry3d& pose) : obj_(obj), pose_(pose) {}
    void add(TriangleMesh mesh, const Eigen::Vector3f& color, float reflectivity = 0.5f,
             float opacity = 1.f);
    void face(PrintedFace face);  // local frame, moved to the world here
    const Eigen::Isometry3d& pose() const { return pose_; }

private:
    SceneObject& obj_;
    Eigen::Isometry3d pose_;
};

struct BuildContext {
    std::filesystem::path scene_dir;  // mesh files are relative to the scene file
};

using BuildFn = void (*)(const Fields& f, PartSink& out, const BuildContext& ctx);

// nullptr when the kind is unknown.
BuildFn findBuilder(const std::string& kind);
std::vector<std::string> builderKinds();

// Builders, by family (scene_builders_*.cpp).
void buildBox(const Fields&, PartSink&, const BuildContext&);
void buildCylinder(const Fields&, PartSink&, const BuildContext&);
void buildExtrusion(const Fields&, PartSink&, const BuildContext&);
void buildMesh(const Fields&, PartSink&, const BuildContext&);
void buildWall(const Fields&, PartSink&, const BuildContext&);
void buildTable(const Fields&, PartSink&, const BuildContext&);
void buildRack(const Fields&, PartSink&, const BuildContext&);
void buildMachine(const Fields&, PartSink&, const BuildContext&);
void buildGuardrail(const Fields&, PartSink&, const BuildContext&);
void buildCone(const Fields&, PartSink&, const BuildContext&);

void buildLadder(const Fields&, PartSink&, const BuildContext&);
void buildBricks(const Fields&, PartSink&, const BuildContext&);
void buildForklift(const Fields&, PartSink&, const BuildContext&);
void buildLiftTable(const Fields&, PartSink&, const BuildContext&);
void buildCart(const Fields&, PartSink&, const BuildContext&);

void buildWorker(const Fields&, PartSink&, const BuildContext&);
void buildPpeOnFloor(const Fields&, PartSink&, const BuildContext&);
void buildCord(const Fields&, PartSink&, const BuildContext&);
void buildPuddle(const Fields&, PartSink&, const BuildContext&);
void buildSign(const Fields&, PartSink&, const BuildContext&);
void buildWaterContainer(const Fields&, PartSink&, const BuildContext&);
void buildPaintCan(const Fields&, PartSink&, const BuildContext&);

// Bricks are shared by several builders (a pallet on forks, a lift platform).
void addBrickStack(PartSink& out, const Eigen::Vector3d& base, int cols, int rows, int layers,
                   double yaw = 0);

}  // namespace sitewalk::robot::sim
