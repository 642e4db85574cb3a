// sitewalk-bench slam [--json] [--max-seconds S] [--sequences A,B,C,corridor] [--no-gicp]
//                     [--lidar-only | --lidar-imu] [--trace] [--odometry-only] [--seed N] [--every-sweep]
//                     [--lidars 32beam,l1]
// --lidars: the sensors to simulate on each walk (default both): the 32-beam sensor's figures
// under the existing names, the Go2's built-in Unitree L1's under "l1" (with odometry and
// LiDAR alone, SLAM settings from core/slam/lidar_profile).
// --every-sweep: every sweep is processed in turn, none dropped (no real-time arrival): the
// figures `sitewalk-cli slam` gives on the same walk written out by `sitewalk-cli dataset`.
// --seed: the simulator's noise seed (range noise, odometry noise; default 1), to see how much
// a figure owes to one draw of the noise.
// A sweep that arrives while one is processing waits (one slot, newest wins) and counts as
// dropped when a newer one replaces it. RTE uses 10 m segments (`rte_segment_m` says so; half
// the path when it is shorter than 10 m).
// By default SlamSystem gets the robot's leg odometry/IMU with each sweep, as the console and
// the navigation driver give it; the LiDAR-alone figures are printed beside them
// (`sitewalk_lidar_only`), or alone with --lidar-only; for the L1 also with its own IMU's
// attitude and no leg odometry (`sitewalk_lidar_imu`; alone with --lidar-imu). --trace prints
// every sweep's error (with --odometry-only, LidarOdometry's own trace).
// Runs the simulator's sequences through SlamSystem and, in the same run, PCL's GICP
// frame-to-frame as the baseline; prints accuracy (ATE, RTE), per-sweep cost on one core
// (thread CPU time), dropped sweeps under real-time arrival, loop closure's effect on the
// corridor's end-point drift, and peak RSS.
// GCC 12 reports false array-bounds errors inside Eigen's umeyama as PCL instantiates it.
#pragma GCC diagnostic ignored "-Warray-bounds"
#pragma GCC diagnostic ignored "-Wstringop-overflow"
#include <QStringList>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <pcl/registration/gicp.h>
#include <sys/resource.h>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/cpu_clock.hpp"
#include "bench/bench.hpp"
#include "bench/bench_slam_backend.hpp"
#include "bench/bench_stats.hpp"
#include "bench/bench_text.hpp"
#include "core/dataset/slam_run.hpp"
#include "core/slam/lidar_profile.hpp"
#include "core/slam/slam_system.hpp"
#include "core/slam/trajectory_error.hpp"
#include "robot/sim/sim_sequence.hpp"

namespace sitewalk::bench {

using core::Pose3;
using core::Timestamp;
namespace slam = core::slam;
namespace sim = robot::sim;

namespace {


double percentile(const std::vector<double>& v, double p) { return nearestRankPercentile(v, p); }

constexpr double kDeg = 180.0 / M_PI;

// One trace line's error part: position error in the true base frame (along, left, up) and
// the heading error (deg).
std::string errorText(const Pose3& est, const Pose3& gt) {
    const Eigen::Vector3d d = gt.linear().transpose() * (est.translation() - gt.translation());
    const Eigen::Vector3d rpy = core::rollPitchYaw(gt.linear().transpose() * est.linear()) * kDeg;
    char buf[160];
    std::snprintf(buf, sizeof(buf), "err=%.3f (%+.3f %+.3f %+.3f) rpy(%+.2f %+.2f %+.2f)", d.norm(), d.x(), d.y(),
                  d.z(), rpy.x(), rpy.y(), rpy.z());
    return buf;
}

struct Sample {
    Timestamp stamp;
    Pose3 gt;  // world <- base
};

struct Trajectories {
    std::vector<Pose3> est, gt;  // base poses, both relative to their first
};

struct Figures {
    slam::TrajectoryError error;
    double median_ms = 0, p95_ms = 0;
    std::size_t sweeps = 0, dropped = 0;
};

// Real-time arrival at the sweep rate, one pending slot, newest wins (as the autonomy worker
// runs): a sweep that arrives while one is processing waits in the slot; a newer arrival
// replaces it (dropped); the waiting one runs as soon as the processor is free. Calls
// `process(k)` (returning its cost in ms) in the order a real worker would, counts drops.
template <class Arrival, class Process>
std::size_t runRealTime(std::size_t n, Arrival arrival, Process process) {
    double busy_until = -1e9;
    std::optional<std::size_t> pending;
    std::size_t dropped = 0;
    auto run = [&](std::size_t k, double start) { busy_until = start + process(k) * 1e-3; };
    for (std::size_t k = 0; k < n; ++k) {
        const double a = arrival(k);
        if (pending && busy_until <= a) {  // the waiting sweep ran before this one arrived
            run(*pending, busy_until);
            pending.reset();
        }
        if (busy_until <= a) {
            run(k, a);
            continue;
        }
        if (pending) ++dropped;  // the newer sweep replaces the waiting one
        pending = k;
    }
    if (pending) run(*pending, busy_until);
    return dropped;
}

struct SequenceData {
    std::vector<core::PointCloud> sweeps;
    core::dataset::PoseSamples odom;  // the robot's odometry at the state rate
    Pose3 extrinsic = Pose3::Identity();
    slam::LidarProfile profile = slam::LidarProfile::Spinning;

    Pose3 odomInSweep(std::size_t k, double u) const { return core::dataset::odometryInSweep(odom, sweeps[k], u); }
    Pose3 odomAtMiddle(std::size_t k) const { return odomInSweep(k, 0.5); }
};

// Points per sweep, on average (the L1's vary with what its dome sees).
double meanPoints(const SequenceData& d) {
    double n = 0;
    for (const auto& c : d.sweeps) n += static_cast<double>(c.size());
    return d.sweeps.empty() ? 0.0 : n / static_cast<double>(d.sweeps.size());
}

using Inputs = core::dataset::SlamInputs;

// How sweeps reach the SLAM: as a real worker gets them (one waiting slot, newest wins,
// drops counted), or every one in turn (what `sitewalk-cli slam` does with a dataset).
enum class Feed { RealTime, EverySweep };

template <class Process>
std::size_t runSweeps(std::size_t n, Feed mode, const std::vector<core::PointCloud>& sweeps, Process process) {
    if (mode == Feed::EverySweep) {
        for (std::size_t k = 0; k < n; ++k) process(k);
        return 0;
    }
    return runRealTime(n, [&](std::size_t k) { return sweeps[k].stamp.seconds() + 0.1; }, process);  // whole at its end
}

Figures runSlam(sim::SimSequence& seq, const SequenceData& data, bool loops, Inputs inputs, Feed mode,
                bool trace = false) {
    slam::SlamConfig cfg = slam::slamConfigFor(data.profile, data.extrinsic);
    cfg.loop_closure = loops;
    core::dataset::SlamRun run(cfg, inputs, &data.odom);
    std::vector<double> ms;
    std::optional<Timestamp> first;
    const std::size_t dropped = runSweeps(data.sweeps.size(), mode, data.sweeps, [&](std::size_t k) {
        const double t0 = runtime::threadCpuMs();
        const auto u = run.process(data.sweeps[k]);
        const double cost = runtime::threadCpuMs() - t0;
        ms.push_back(cost);
        if (u.processed && !first) first = u.stamp;
        if (trace && first) {
            // Live pose (what the robot uses now) against the truth, and the odometry's own
            const Pose3 gt = seq.gtBasePoseAt(*first).inverse() * seq.gtBasePoseAt(u.stamp);
            const auto odo = run.system().odometryPoseAt(u.stamp);
            std::fprintf(stderr, "%5.2f %-12s fit=%.2f ms=%6.1f %s odo_%s%s%s%s%s%s\n", u.stamp.seconds(),
                         slam::toString(u.state), u.fitness, cost, errorText(u.pose, gt).c_str(),
                         odo ? errorText(*odo, gt).c_str() : "-", u.keyframe_added ? " KF" : "",
                         u.loop_closed ? " LOOP" : "", u.relocalized ? " RELOC" : "", u.note.empty() ? "" : " ",
                         u.note.c_str());
        }
        return cost;
    });
    Figures f;
    f.sweeps = data.sweeps.size();
    f.dropped = dropped;
    f.median_ms = percentile(ms, 0.5);
    f.p95_ms = percentile(ms, 0.95);
    f.error = run.error([&](Timestamp t) { return seq.gtBasePoseAt(t); });
    return f;
}

// LidarOdometry alone (no keyframes or loops), with an optional per-sweep trace on stderr:
// where the time goes and where the error comes from.
Figures runOdometry(sim::SimSequence& seq, const SequenceData& data, Inputs inputs, bool trace) {
    slam::LidarOdometry odom(slam::slamConfigFor(data.profile, data.extrinsic).odometry);
    odom.resetTo(data.extrinsic, true);
    const Pose3& E = data.extrinsic;
    std::vector<double> ms;
    Trajectories t;
    Pose3 gt0inv = Pose3::Identity();
    for (std::size_t k = 0; k < data.sweeps.size(); ++k) {
        const double t0 = runtime::threadCpuMs();
        slam::MotionHints hints;
        if (inputs != Inputs::LidarOnly) {
            const Pose3 mid = data.odomAtMiddle(k);
            if (k > 0) hints.motion = E.inverse() * (data.odomAtMiddle(k - 1).inverse() * mid) * E;
            hints.sweep_motion = E.inverse() * (data.odomInSweep(k, 0).inverse() * data.odomInSweep(k, 1)) * E;
            hints.attitude_only = inputs == Inputs::WithImu;  // only their rotations are used
            hints.up = (mid.linear() * E.linear()).transpose() * Eigen::Vector3d::UnitZ();
        }
        const auto r = odom.registerSweep(data.sweeps[k], hints);
        const double cost = runtime::threadCpuMs() - t0;
        ms.push_back(cost);
        if (!r.accepted && t.est.empty()) continue;
        if (t.est.empty()) gt0inv = seq.gtBasePoseAt(r.stamp).inverse();
        const Pose3 gt = gt0inv * seq.gtBasePoseAt(r.stamp), est = r.pose * E.inverse();
        t.est.push_back(est);
        t.gt.push_back(gt);
        if (trace) {
            const Eigen::Vector3d gt_rpy = core::rollPitchYaw(gt.linear()) * kDeg;
            std::fprintf(stderr,
                         "%4zu t=%7.2f %-12s fit=%.2f it=%2d corr=%5d struct=%4zu info=(%.0f %.0f %.0f) held=%d "
                         "rmse=%.3f ms=%6.1f map=%zu sigma=%.3f %s guess_%s "
                         "gt=(%.2f %.2f %.1f) gt_rp(%+.2f %+.2f)%s%s\n",
                         k, r.stamp.seconds(), slam::toString(r.state), r.fitness, r.iterations, r.correspondences,
                         r.structure_points, r.information(0), r.information(1), r.information(2), r.held_directions,
                         r.rmse, cost, odom.map().pointCount(), odom.sigma(), errorText(est, gt).c_str(),
                         errorText(r.predicted * E.inverse(), gt).c_str(), gt.translation().x(),
                         gt.translation().y(), gt_rpy.z(), gt_rpy.x(), gt_rpy.y(), r.note.empty() ? "" : " ",
                         r.note.c_str());
        }
    }
    Figures f;
    f.sweeps = data.sweeps.size();
    f.median_ms = percentile(ms, 0.5);
    f.p95_ms = percentile(ms, 0.95);
    f.error = slam::trajectoryError(t.est, t.gt);
    return f;
}

Figures runGicp(sim::SimSequence& seq, const SequenceData& data, double voxel, Feed mode) {
    using Cloud = pcl::PointCloud<pcl::PointXYZ>;
    std::vector<double> ms;
    Trajectories t;
    Cloud::Ptr previous;
    Pose3 pose = data.extrinsic, last_step = Pose3::Identity();
    Pose3 gt0inv = Pose3::Identity();
    bool first = true;
    const std::size_t dropped = runSweeps(data.sweeps.size(), mode, data.sweeps, [&](std::size_t k) {
        const auto& sweep = data.sweeps[k];
        const double t0 = runtime::threadCpuMs();
        Cloud::Ptr raw(new Cloud), cloud(new Cloud);
        raw->reserve(sweep.size());
        for (const auto& p : sweep.points)
            if (p.allFinite() && p.norm() > 0.4f) raw->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
        pcl::VoxelGrid<pcl::PointXYZ> vg;
        vg.setInputCloud(raw);
        vg.setLeafSize(static_cast<float>(voxel), static_cast<float>(voxel), static_cast<float>(voxel));
        vg.filter(*cloud);
        if (previous && !cloud->empty()) {
            pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> gicp;
            gicp.setInputSource(cloud);
            gicp.setInputTarget(previous);
            gicp.setMaxCorrespondenceDistance(1.0);
            gicp.setMaximumIterations(30);
            Cloud aligned;
            gicp.align(aligned, last_step.matrix().cast<float>());
            if (gicp.hasConverged()) {
                Pose3 step;
                step.matrix() = gicp.getFinalTransformation().cast<double>();
                last_step = step;
            }
            pose = pose * last_step;
        }
        previous = cloud;
        const double cost = runtime::threadCpuMs() - t0;
        ms.push_back(cost);
        const Pose3 gt = seq.gtBasePoseAt(sweep.stamp);
        if (first) gt0inv = gt.inverse(), first = false;
        t.est.push_back(pose * data.extrinsic.inverse());
        t.gt.push_back(gt0inv * gt);
        return cost;
    });
    Figures f;
    f.sweeps = data.sweeps.size();
    f.dropped = dropped;
    f.median_ms = percentile(ms, 0.5);
    f.p95_ms = percentile(ms, 0.95);
    f.error = slam::trajectoryError(t.est, t.gt);
    return f;
}

nlohmann::json toJson(const Figures& f) {
    nlohmann::json j = core::dataset::errorJson(f.error);
    j["median_ms"] = f.median_ms;
    j["p95_ms"] = f.p95_ms;
    j["sweeps"] = f.sweeps;
    j["dropped_sweeps"] = f.dropped;
    return j;
}

// Every option `sitewalk-bench slam` and its back-end runs (bench_slam_backend) read. An option that is
// not here is refused: a mistyped one used to be ignored and the whole 15-minute bench ran.
constexpr std::array kSlamFlags = {"--json",        "--no-gicp",         "--odometry-only",   "--trace",
                                   "--lidar-only",  "--lidar-imu", "--backend-only",    "--no-backend",      "--no-loop-run",
                                   "--no-drifting-run", "--isotropic-loops", "--print-loops", "--every-sweep"};
constexpr std::array kSlamValued = {"--max-seconds",  "--sequences",    "--backend-scene", "--backend-seconds",
                                    "--long-minutes", "--long-columns", "--report-every",  "--seed", "--lidars"};

void slamUsage(std::FILE* to) {
    std::fprintf(to, "%s\n", qPrintable(tr("Usage: sitewalk-bench slam [--json] [--sequences A,B,C,corridor] "
                                            "[--max-seconds S] [--lidar-only] [--lidar-imu] [--odometry-only] [--no-gicp] [--trace] "
                                            "[--no-backend | --backend-only] [--backend-seconds S] [--long-minutes M] "
                                            "[--seed N] [--every-sweep] [--lidars 32beam,l1]")));
}

// Empty when the options are usable, else what is wrong with them.
QString slamOptionError(const QStringList& args) {
    auto known = [](const auto& list, const QString& a) {
        return std::any_of(list.begin(), list.end(), [&](const char* k) { return a == QLatin1String(k); });
    };
    for (int i = 0; i < args.size(); ++i) {
        if (known(kSlamFlags, args[i])) continue;
        if (!known(kSlamValued, args[i]))
            return tr("sitewalk-bench slam: unknown option '%1'.").arg(args[i]);
        if (i + 1 >= args.size()) return tr("sitewalk-bench slam: %1 needs a value.").arg(args[i]);
        const QString& v = args[++i];
        bool number = false;
        const double x = v.toDouble(&number);
        if (args[i - 1] == "--lidars") {
            for (const QString& l : v.split(','))
                if (l != "32beam" && l != "l1")
                    return tr("sitewalk-bench slam: --lidars takes 32beam, l1 or both (32beam,l1), not '%1'.").arg(v);
            continue;
        }
        if (args[i - 1] != "--sequences" && args[i - 1] != "--backend-scene" && (!number || !(x > 0)))
            return tr("sitewalk-bench slam: %1 takes a number above 0, not '%2'.").arg(args[i - 1], v);
    }
    return {};
}

}  // namespace

int benchSlam(const QStringList& args) {
    if (args.contains("--help") || args.contains("-h")) {
        slamUsage(stdout);
        return 0;
    }
    if (const QString error = slamOptionError(args); !error.isEmpty()) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        slamUsage(stderr);
        return 2;
    }
    const bool json = args.contains("--json");
    const bool gicp = !args.contains("--no-gicp");
    const bool odometry_only = args.contains("--odometry-only");
    const bool trace = args.contains("--trace");
    const Feed feed = args.contains("--every-sweep") ? Feed::EverySweep : Feed::RealTime;
    const Inputs inputs = args.contains("--lidar-only") ? Inputs::LidarOnly
                          : args.contains("--lidar-imu") ? Inputs::WithImu
                                                         : Inputs::WithOdometry;
    double max_seconds = 240;
    std::uint64_t seed = sim::SimConfig{}.seed;
    QStringList names = {"A", "B", "C", "corridor"};
    QStringList lidars = {"32beam", "l1"};
    for (int i = 0; i + 1 < args.size(); ++i) {
        if (args[i] == "--max-seconds") max_seconds = args[i + 1].toDouble();
        if (args[i] == "--seed") seed = args[i + 1].toULongLong();
        if (args[i] == "--sequences") names = args[i + 1].split(',');
        if (args[i] == "--lidars") lidars = args[i + 1].split(',');
    }
    const bool run_32 = lidars.contains("32beam"), run_l1 = lidars.contains("l1");
    if (args.contains("--backend-only")) names.clear();  // loop closure / long run only (bench_slam_backend)
    nlohmann::json out;
    out["benchmark"] = "slam";
    out["cpu_time"] = "thread CPU time per sweep, one core";
    out["gicp_voxel_m"] = 0.2;
    out["seed"] = seed;
    out["ate"] = "ate_m: RMS position error, both trajectories from their first pose (the map as shown); "
                 "ate_aligned_m: the same after the best rigid fit of the estimate onto the truth (TUM / evo --align)";
    out["dropped"] = feed == Feed::RealTime
                         ? "sweeps replaced in the one waiting slot (newest wins) under real-time arrival"
                         : "none: --every-sweep processes every sweep in turn (as sitewalk-cli slam does)";
    out["inputs"] = inputs == Inputs::WithOdometry
                        ? "LiDAR + the robot's leg odometry/IMU as motion prior (as the console and nav pass it); "
                          "sitewalk_lidar_only: LiDAR alone; l1.sitewalk_lidar_imu: the L1 + its own IMU's attitude"
                    : inputs == Inputs::WithImu ? "LiDAR + an IMU's attitude (no leg odometry)"
                                                : "LiDAR alone; l1.sitewalk_lidar_imu: the L1 + its own IMU's attitude";
    // One simulated walk with the given LiDAR, all its sweeps and the robot's odometry
    auto collect = [&](const QString& name, sim::LidarKind kind) {
        sim::SimSequenceConfig cfg;
        cfg.max_duration_s = max_seconds;
        cfg.sim.seed = seed;
        cfg.sim.lidar_kind = kind;
        auto seq = std::make_unique<sim::SimSequence>(sim::loadSceneShared(name.toStdString()), cfg);
        SequenceData data;
        data.extrinsic = seq->lidarExtrinsic();
        data.profile = kind == sim::LidarKind::UnitreeL1 ? slam::LidarProfile::UnitreeL1 : slam::LidarProfile::Spinning;
        while (auto s = seq->next()) {
            data.sweeps.push_back(std::move(s->sweep.cloud));
            for (const auto& st : s->states) data.odom.push_back({st.stamp, st.odom_pose});
        }
        return std::make_pair(std::move(seq), std::move(data));
    };
    out["lidars"] = lidars.join(',').toStdString();
    for (const QString& name : names) {
        nlohmann::json entry;
        try {
            // The Go2's own Unitree L1 beside the 32-beam sensor, on the same walk (same seed)
            if (run_l1) {
                auto [l1_seq, l1_data] = collect(name, sim::LidarKind::UnitreeL1);
                nlohmann::json l1{{"points_per_sweep", meanPoints(l1_data)}};
                if (odometry_only) {
                    l1["odometry"] = toJson(runOdometry(*l1_seq, l1_data, inputs, trace && !run_32));
                } else {
                    l1["sitewalk"] = toJson(runSlam(*l1_seq, l1_data, true, inputs, feed, trace && !run_32));
                    if (inputs == Inputs::WithOdometry)
                        l1["sitewalk_lidar_only"] = toJson(runSlam(*l1_seq, l1_data, true, Inputs::LidarOnly, feed));
                    // The L1's own IMU (its attitude; no leg odometry) beside LiDAR alone
                    if (inputs != Inputs::WithImu)
                        l1["sitewalk_lidar_imu"] = toJson(runSlam(*l1_seq, l1_data, true, Inputs::WithImu, feed));
                }
                entry["l1"] = l1;
            }
            if (!run_32) {
                out["sequences"][name.toStdString()] = entry;
                if (!json) std::printf("%s: %s\n", name.toUtf8().constData(), entry.dump().c_str());
                std::fflush(stdout);
                continue;
            }
            auto [seq_ptr, data] = collect(name, sim::LidarKind::Helios32);
            sim::SimSequence& seq = *seq_ptr;
            entry["points_per_sweep"] = data.sweeps.empty() ? 0 : data.sweeps.front().size();
            if (odometry_only) {
                entry["odometry"] = toJson(runOdometry(seq, data, inputs, trace));
                out["sequences"][name.toStdString()] = entry;
                if (!json) std::printf("%s: %s\n", name.toUtf8().constData(), entry.dump().c_str());
                std::fflush(stdout);
                continue;
            }
            const Figures ours = runSlam(seq, data, true, inputs, feed, trace);
            entry["sitewalk"] = toJson(ours);
            std::optional<Figures> lidar_only;
            if (inputs == Inputs::WithOdometry) {
                lidar_only = runSlam(seq, data, true, Inputs::LidarOnly, feed);
                entry["sitewalk_lidar_only"] = toJson(*lidar_only);
            }
            if (name == "corridor") {
                const Figures no_loops = runSlam(seq, data, false, inputs, feed);
                entry["without_loop_closure"] = toJson(no_loops);
                const double with = ours.error.end_drift_m, without = no_loops.error.end_drift_m;
                entry["loop_closure_drift_ratio"] = without > 0 ? with / without : 0.0;
            }
            if (gicp) {
                const Figures base = runGicp(seq, data, 0.2, feed);
                entry["gicp"] = toJson(base);
                entry["speedup_vs_gicp"] = ours.median_ms > 0 ? base.median_ms / ours.median_ms : 0.0;
                if (lidar_only)
                    entry["speedup_vs_gicp_lidar_only"] =
                        lidar_only->median_ms > 0 ? base.median_ms / lidar_only->median_ms : 0.0;
            }
        } catch (const std::exception& e) {
            entry["error"] = e.what();
        }
        out["sequences"][name.toStdString()] = entry;
        if (!json) std::printf("%s: %s\n", name.toUtf8().constData(), entry.dump().c_str());
        std::fflush(stdout);
    }
    if (!args.contains("--no-backend")) out["backend"] = benchSlamBackend(args);
    if (!json && out.contains("backend")) std::printf("backend: %s\n", out["backend"].dump().c_str());
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    out["peak_rss_mb"] = static_cast<double>(ru.ru_maxrss) / 1024.0;
    if (json) std::printf("%s\n", out.dump(2).c_str());
    else std::printf("peak RSS: %.1f MB\n", static_cast<double>(ru.ru_maxrss) / 1024.0);
    return 0;
}

}  // namespace sitewalk::bench
