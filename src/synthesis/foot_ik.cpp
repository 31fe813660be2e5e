#include "synthesis/foot_ik.h"

#include <algorithm>
#include <cmath>

namespace mocapnav::synthesis {

void SolveLegIk(const CharacterRig& rig, Pose& pose, int side, const Eigen::Vector3d& target,
                double weight, const Eigen::Quaterniond* foot_world, double softness) {
    const auto i = static_cast<size_t>(side);
    SolveTwoBoneIk(*rig.skeleton, pose, {rig.hip[i], rig.knee[i], rig.ankle[i]}, target, weight,
                   foot_world, softness);
}

void SolveTwoBoneIk(const mocap::Skeleton& s, Pose& pose, const std::array<int, 3>& chain,
                    const Eigen::Vector3d& target, double weight,
                    const Eigen::Quaterniond* end_world, double softness) {
    if (weight <= 0) return;
    const int hip = chain[0], knee = chain[1], ankle = chain[2];
    std::vector<Eigen::Quaterniond> world;
    Eigen::Matrix3Xd p;
    PoseJointRotations(s, pose, world);
    PoseJointPositions(s, pose, p);
    const Eigen::Vector3d H = p.col(hip), K = p.col(knee), A = p.col(ankle);
    const double l1 = (K - H).norm(), l2 = (A - K).norm();
    Eigen::Vector3d to_target = target - H;
    // Soft IK: within the last few per cent of the leg's length the reach approaches full
    // extension exponentially, so the knee straightens smoothly instead of popping.
    const double reach = l1 + l2, soft = softness * reach, hard = reach - soft;
    double d = to_target.norm();
    if (d > hard && soft > 0) {
        d = hard + soft * (1 - std::exp(-(d - hard) / soft));
        to_target = to_target.normalized() * d;
    }
    d = std::clamp(d, std::abs(l1 - l2) + 1e-6, reach - 1e-6);
    // 1. Knee: bend or straighten about the leg plane's normal to reach distance d.
    Eigen::Vector3d n = (K - H).cross(A - K);
    if (n.norm() < 1e-9)
        n = world[static_cast<size_t>(hip)] * Eigen::Vector3d::UnitX();  // straight leg: hinge axis
    n.normalize();
    const double interior_now =
        std::acos(std::clamp((H - K).normalized().dot((A - K).normalized()), -1.0, 1.0));
    const double interior_want =
        std::acos(std::clamp((l1 * l1 + l2 * l2 - d * d) / (2 * l1 * l2), -1.0, 1.0));
    Eigen::Quaterniond bend(Eigen::AngleAxisd(interior_now - interior_want, n));
    if (std::abs(std::acos(std::clamp((H - K).normalized().dot((bend * (A - K)).normalized()), -1.0,
                                      1.0)) -
                 interior_want) > 1e-6) {
        bend = Eigen::Quaterniond(Eigen::AngleAxisd(interior_want - interior_now, n));
    }
    const Eigen::Vector3d A1 = K + bend * (A - K);
    // 2. Hip: swing the leg so the ankle points at the target.
    const Eigen::Quaterniond swing = Eigen::Quaterniond::FromTwoVectors(A1 - H, to_target);
    const Eigen::Quaterniond hip_world = swing * world[static_cast<size_t>(hip)];
    const Eigen::Quaterniond knee_world = swing * bend * world[static_cast<size_t>(knee)];
    const Eigen::Quaterniond parent_world = world[static_cast<size_t>(s.parent(hip))];
    const Eigen::Quaterniond hip_local = parent_world.inverse() * hip_world;
    const Eigen::Quaterniond knee_local = hip_world.inverse() * knee_world;
    // The foot keeps its world orientation (or takes the one given).
    const Eigen::Quaterniond ankle_local =
        knee_world.inverse() * (end_world ? *end_world : world[static_cast<size_t>(ankle)]);
    auto& r = pose.rotations;
    r[static_cast<size_t>(hip)] = r[static_cast<size_t>(hip)].slerp(weight, hip_local);
    r[static_cast<size_t>(knee)] = r[static_cast<size_t>(knee)].slerp(weight, knee_local);
    r[static_cast<size_t>(ankle)] = r[static_cast<size_t>(ankle)].slerp(weight, ankle_local);
}

void PlantFeet(const CharacterRig& rig, std::vector<SynthFrame>& frames, double fps, int fade) {
    const int n = static_cast<int>(frames.size());
    const double heel_band = 0.015 / rig.unit_to_m;  // the heel is down within 1.5 cm of its lowest
    std::vector<Eigen::Matrix3Xd> p(static_cast<size_t>(n));
    std::vector<std::vector<Eigen::Quaterniond>> world(static_cast<size_t>(n));
    for (int side = 0; side < 2; ++side) {
        const int ankle = rig.ankle[static_cast<size_t>(side)],
                  toe = rig.toe[static_cast<size_t>(side)];
        for (int f = 0; f < n; ++f) {
            PoseJointPositions(*rig.skeleton, frames[static_cast<size_t>(f)].pose,
                               p[static_cast<size_t>(f)]);
            PoseJointRotations(*rig.skeleton, frames[static_cast<size_t>(f)].pose,
                               world[static_cast<size_t>(f)]);
        }
        std::vector<Eigen::Vector3d> target(static_cast<size_t>(n));
        std::vector<Eigen::Quaterniond> foot(static_cast<size_t>(n));
        std::vector<double> weight(static_cast<size_t>(n), 0.0);
        for (int f = 0; f < n;) {
            if (frames[static_cast<size_t>(f)].contact[static_cast<size_t>(side)] <= 0.5) {
                ++f;
                continue;
            }
            int e = f;
            while (e + 1 < n &&
                   frames[static_cast<size_t>(e + 1)].contact[static_cast<size_t>(side)] > 0.5)
                ++e;
            const int next = e + 1;
            // The plant is the frame where the ankle is lowest (flat foot); the heel stays there
            // while it is down, then the toe stays there and the foot rolls about it.
            int flat = f;
            for (int k = f; k <= e; ++k) {
                if (p[static_cast<size_t>(k)](1, ankle) < p[static_cast<size_t>(flat)](1, ankle))
                    flat = k;
            }
            // The contact starts as soon as the heel is on the floor, and lasts while the toe is:
            // blended contact flags lag a foot that lands (or leaves) within a frame or two.
            const double floor_ankle = p[static_cast<size_t>(flat)](1, ankle),
                         floor_toe = p[static_cast<size_t>(flat)](1, toe);
            const double near = 0.02 / rig.unit_to_m;
            for (int k = 0;
                 k < 4 && f > 0 && p[static_cast<size_t>(f - 1)](1, ankle) < floor_ankle + near;
                 ++k)
                --f;
            for (int k = 0;
                 k < 4 && e + 1 < n && p[static_cast<size_t>(e + 1)](1, toe) < floor_toe + near;
                 ++k)
                ++e;
            const Eigen::Vector3d ankle_plant = p[static_cast<size_t>(flat)].col(ankle);
            const Eigen::Vector3d toe_plant = p[static_cast<size_t>(flat)].col(toe);
            // Inside the contact: the plant. Before it: easing into the plant. After it: the
            // correction the contact ends with, fading on top of the foot's own lift.
            auto plant_target = [&](int k, Eigen::Vector3d& t, Eigen::Quaterniond& q) {
                const auto& pk = p[static_cast<size_t>(k)];
                q = world[static_cast<size_t>(k)]
                         [static_cast<size_t>(ankle)];  // the foot keeps its animated roll
                if (k <= flat || pk(1, ankle) <= ankle_plant.y() + heel_band) {
                    t = ankle_plant;
                } else {
                    t = toe_plant - (pk.col(toe) - pk.col(ankle));
                }
            };
            Eigen::Vector3d t_in, t_out;
            Eigen::Quaterniond q_in, q_out;
            plant_target(f, t_in, q_in);
            plant_target(e, t_out, q_out);
            const Eigen::Vector3d offset_out = t_out - p[static_cast<size_t>(e)].col(ankle);
            // A foot that the plant held far from where the blend put it lets go over more
            // frames, so it never catches up faster than kCatchUp on top of its own motion
            // (a fixed fade let it jump 25 cm a frame after a turn).
            constexpr double kCatchUp = 1.0;  // m/s
            const int fade_out = std::clamp(
                static_cast<int>(std::ceil(offset_out.norm() * rig.unit_to_m * fps / kCatchUp)),
                fade, 3 * fade);
            for (int k = std::max(0, f - fade); k <= std::min(n - 1, e + fade_out); ++k) {
                const double u = k < f   ? static_cast<double>(k - (f - fade)) / (fade + 1)
                                 : k > e ? static_cast<double>((e + fade_out) - k) / (fade_out + 1)
                                         : 1.0;
                const double w = u * u * (3 - 2 * u);  // ease in and out
                if (w <= weight[static_cast<size_t>(k)]) continue;
                const auto& pk = p[static_cast<size_t>(k)];
                if (k >= f && k <= e) {
                    weight[static_cast<size_t>(k)] = 1.0;
                    plant_target(k, target[static_cast<size_t>(k)], foot[static_cast<size_t>(k)]);
                } else if (k < f) {
                    // Landing: the heel decelerates into its plant instead of skidding in.
                    weight[static_cast<size_t>(k)] = w;
                    target[static_cast<size_t>(k)] = t_in;
                    foot[static_cast<size_t>(k)] =
                        world[static_cast<size_t>(k)][static_cast<size_t>(ankle)];
                } else {
                    // Leaving: the correction fades on top of the foot's own lift.
                    weight[static_cast<size_t>(k)] = w;
                    target[static_cast<size_t>(k)] = pk.col(ankle) + offset_out;
                    foot[static_cast<size_t>(k)] =
                        world[static_cast<size_t>(k)][static_cast<size_t>(ankle)];
                }
            }
            f = std::max(next, e + 1);
        }
        // Swing clearance: a swinging foot whose ankle or toe comes within kClearance of the
        // floor is lifted by IK (blending averages swing peaks that are not quite in phase, so a
        // blended foot can scuff the floor where no source foot did).
        constexpr double kClearance = 0.025;
        double floor_ankle = 1e300, floor_toe = 1e300;
        for (const auto& q : p) {
            floor_ankle = std::min(floor_ankle, q(1, ankle));
            floor_toe = std::min(floor_toe, q(1, toe));
        }
        for (int f = 0; f < n; ++f) {
            if (weight[static_cast<size_t>(f)] > 0) continue;
            const auto& q = p[static_cast<size_t>(f)];
            const double lift = std::max(floor_ankle + kClearance / rig.unit_to_m - q(1, ankle),
                                         floor_toe + kClearance / rig.unit_to_m - q(1, toe));
            if (lift <= 0) continue;
            target[static_cast<size_t>(f)] = q.col(ankle) + Eigen::Vector3d(0, lift, 0);
            foot[static_cast<size_t>(f)] =
                world[static_cast<size_t>(f)][static_cast<size_t>(ankle)];
            weight[static_cast<size_t>(f)] = 1.0;
        }
        for (int f = 0; f < n; ++f) {
            if (weight[static_cast<size_t>(f)] > 0) {
                SolveLegIk(rig, frames[static_cast<size_t>(f)].pose, side,
                           target[static_cast<size_t>(f)], weight[static_cast<size_t>(f)],
                           &foot[static_cast<size_t>(f)]);
            }
        }
    }
}

}  // namespace mocapnav::synthesis
