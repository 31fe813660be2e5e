#include "synthesis/support_planting.h"

#include <algorithm>
#include <cmath>

#include "synthesis/foot_ik.h"
#include "synthesis/quality_metrics.h"
#include "synthesis/sequence_smoothing.h"

namespace mocapnav::synthesis {
namespace {

// Horizontal targets (file frame x, z) of one support point over frames, where `set`: kRest
// where it rests, kCarried where a rest's correction is carried or faded.
constexpr char kRest = 1, kCarried = 2;
struct PointTargets {
    std::vector<Eigen::Vector2d> xz;
    std::vector<char> set;
};

// `surface[f]`: the point's capsule surface height above its resting height (NaN where the
// frame is not crawling); `xz[f]` its horizontal position.
PointTargets PlanPoint(const std::vector<double>& surface, const std::vector<Eigen::Vector2d>& xz,
                       int carry, int fade) {
    // A point rests within 3 cm of its resting height: a little above the 2.5 cm within which
    // foot skating counts it, so it is held through every frame the measure counts.
    constexpr double kDown = 0.03;  // m
    const int n = static_cast<int>(surface.size());
    PointTargets out{std::vector<Eigen::Vector2d>(surface.size(), Eigen::Vector2d::Zero()),
                     std::vector<char>(surface.size(), 0)};
    std::vector<std::pair<int, int>> rests;
    for (int f = 0; f < n;) {
        if (!(surface[static_cast<size_t>(f)] < kDown)) {
            ++f;
            continue;
        }
        int e = f;
        while (e + 1 < n && surface[static_cast<size_t>(e + 1)] < kDown) ++e;
        if (e - f >= 2) rests.emplace_back(f, e);  // a touch of a frame or two is no rest
        f = e + 1;
    }
    for (const auto& [a, b] : rests) {
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (int k = a; k <= b; ++k) mean += xz[static_cast<size_t>(k)];
        mean /= b - a + 1;
        for (int k = a; k <= b; ++k) {
            out.xz[static_cast<size_t>(k)] = mean;
            out.set[static_cast<size_t>(k)] = kRest;
        }
    }
    // Between rests: the correction carries across a lift, or fades out where the point stays
    // up longer (or the crawl ends).
    auto offset = [&](int k) -> Eigen::Vector2d {
        return out.xz[static_cast<size_t>(k)] - xz[static_cast<size_t>(k)];
    };
    for (size_t i = 0; i <= rests.size(); ++i) {
        const int from = i == 0 ? -1 : rests[i - 1].second;
        const int to = i == rests.size() ? n : rests[i].first;
        const Eigen::Vector2d o_out = from >= 0 ? offset(from) : Eigen::Vector2d::Zero();
        const Eigen::Vector2d o_in = to < n ? offset(to) : Eigen::Vector2d::Zero();
        const bool joined = from >= 0 && to < n && to - from <= carry;
        for (int k = from + 1; k < to; ++k) {
            if (std::isnan(surface[static_cast<size_t>(k)])) continue;
            const Eigen::Vector2d o = CarriedOffset(k, from, to, o_out, o_in, joined, fade);
            out.xz[static_cast<size_t>(k)] = xz[static_cast<size_t>(k)] + o;
            out.set[static_cast<size_t>(k)] = kCarried;
        }
    }
    return out;
}

// Turns joint `pivot` (its world rotation premultiplied) so that `point` moves toward `target`.
void Aim(const mocap::Skeleton& s, Pose& pose, int pivot, int point,
         const Eigen::Vector3d& target) {
    std::vector<Eigen::Quaterniond> world;
    Eigen::Matrix3Xd p;
    PoseJointRotations(s, pose, world);
    PoseJointPositions(s, pose, p);
    const Eigen::Vector3d from = p.col(point) - p.col(pivot), to = target - p.col(pivot);
    if (from.norm() < 1e-9 || to.norm() < 1e-9) return;
    const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(from, to);
    const Eigen::Quaterniond parent = world[static_cast<size_t>(s.parent(pivot))];
    pose.rotations[static_cast<size_t>(pivot)] =
        (parent.inverse() * turn * world[static_cast<size_t>(pivot)]).normalized();
}

}  // namespace

std::vector<SupportChain> CrawlSupportChains(const CharacterRig& rig) {
    const mocap::Skeleton& s = *rig.skeleton;
    std::vector<SupportChain> out;
    for (int side = 0; side < 2; ++side)
        out.push_back({{rig.hip[static_cast<size_t>(side)], rig.knee[static_cast<size_t>(side)],
                        rig.ankle[static_cast<size_t>(side)]},
                       false});
    // An arm starts at the first joint of arm radius below the trunk (the shoulder); its elbow
    // and wrist are the next two joints down.
    std::vector<int> arm;
    for (const BodyCapsule& c : BodyCapsules(rig)) {
        const bool upper =
            std::find(rig.upper_body.begin(), rig.upper_body.end(), c.to) != rig.upper_body.end();
        if (upper && c.radius_m < 0.05) arm.push_back(c.to);
    }
    for (int shoulder : arm) {
        if (std::find(arm.begin(), arm.end(), s.parent(shoulder)) != arm.end()) continue;
        const std::vector<int> below = s.Children(shoulder);
        if (below.size() != 1) continue;
        const int elbow = below.front();
        const std::vector<int> hand = s.Children(elbow);
        const int head = rig.parts[mocap::BodyPart::kHead];
        if (hand.empty() || shoulder == head || elbow == head) continue;  // the neck's bones
        out.push_back({{shoulder, elbow, hand.front()}, true});
    }
    return out;
}

void PlantCrawlSupports(const CharacterRig& rig, std::vector<SynthFrame>& frames, int first,
                        int last, double fps, double crawl_pelvis_m) {
    first = std::max(0, first);
    last = std::min(last, static_cast<int>(frames.size()) - 1);
    if (last - first < 2) return;
    const mocap::Skeleton& s = *rig.skeleton;
    const size_t n = static_cast<size_t>(last - first + 1);
    std::vector<Eigen::Matrix3Xd> p(n);
    for (size_t f = 0; f < n; ++f)
        PoseJointPositions(s, frames[static_cast<size_t>(first) + f].pose, p[f]);
    // Each point's capsule radius, as the support metric and the renderer see it.
    std::vector<double> radius(static_cast<size_t>(s.num_joints()), 0.045);
    for (const BodyCapsule& c : BodyCapsules(rig)) radius[static_cast<size_t>(c.to)] = c.radius_m;
    const int carry = static_cast<int>(std::lround(1.0 * fps));  // a crawl's lift, at most
    const int fade = std::max(2, static_cast<int>(std::lround(0.2 * fps)));
    for (const SupportChain& chain : CrawlSupportChains(rig)) {
        const int j = chain.support();
        std::vector<double> surface(n);
        std::vector<Eigen::Vector2d> xz(n);
        std::vector<double> sorted;
        for (size_t f = 0; f < n; ++f) {
            const bool crawling = p[f](1, 0) * rig.unit_to_m < crawl_pelvis_m;
            // A wrist under the floor is lifted onto it (below), so rests wherever it is under
            // or on it.
            const double h = p[f](1, j) * rig.unit_to_m - radius[static_cast<size_t>(j)];
            surface[f] = !crawling ? std::nan("") : chain.arm ? std::max(0.0, h) : h;
            xz[f] = Eigen::Vector2d(p[f](0, j), p[f](2, j));
            if (crawling) sorted.push_back(surface[f]);
        }
        if (sorted.size() < 3) return;  // nothing in the stretch is crawling
        std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 20),
                         sorted.end());
        const double rest = sorted[sorted.size() / 20];
        PointTargets t{std::vector<Eigen::Vector2d>(n), std::vector<char>(n, 0)};
        if (rest <= 0.03) {  // else never on the floor: nothing to hold
            for (double& h : surface) h -= rest;
            t = PlanPoint(surface, xz, carry, fade);
        }
        std::vector<Eigen::Quaterniond> world;
        Eigen::Matrix3Xd q;
        for (size_t f = 0; f < n; ++f) {
            if (!chain.arm && !t.set[f]) continue;  // a knee off the floor: nothing to do
            Pose& pose = frames[static_cast<size_t>(first) + f].pose;
            const int end = chain.joints.back();
            PoseJointRotations(s, pose, world);
            const Eigen::Quaterniond end_world = world[static_cast<size_t>(end)];
            if (chain.arm) {
                // An arm: the wrist onto its spot by two-bone IK, and up onto the floor where
                // the clip's arm, longer on this character than on its performer, reached under
                // it; the hand keeps its orientation.
                PoseJointPositions(s, pose, q);
                Eigen::Vector3d target = q.col(end);
                target.y() = std::max(target.y(), radius[static_cast<size_t>(end)] / rig.unit_to_m);
                if (t.set[f]) {
                    target.x() = t.xz[f].x();
                    target.z() = t.xz[f].y();
                }
                if ((target - q.col(end)).norm() > 1e-9)
                    SolveTwoBoneIk(s, pose, chain.joints, target, 1.0, &end_world);
                continue;
            }
            // A knee: the hip turns it onto its spot, then the knee turns the shin back to where
            // the ankle was.
            PoseJointPositions(s, pose, q);
            const int hip = chain.joints[0], knee = chain.joints[1];
            // Resting, on the thigh's sphere about the hip above the spot: aimed at the spot at
            // its own height instead, the knee falls short of it or overshoots (its slide on
            // walk-crawl-walk: 0.0123 -> 0.0073 m/s). Not between rests: there the height
            // change made the largest switch jump 3.2 rad/s, and the knees slid more.
            const Eigen::Vector3d h = q.col(hip);
            const double thigh = (q.col(knee) - h).norm();
            const double across = std::hypot(t.xz[f].x() - h.x(), t.xz[f].y() - h.z());
            double y = q(1, knee);
            if (across < thigh && t.set[f] == kRest) {
                const double down = std::sqrt(thigh * thigh - across * across);
                y = std::abs(h.y() - down - y) < std::abs(h.y() + down - y) ? h.y() - down
                                                                            : h.y() + down;
            }
            Aim(s, pose, hip, knee, Eigen::Vector3d(t.xz[f].x(), y, t.xz[f].y()));
            Aim(s, pose, knee, end, p[f].col(end));
            PoseJointRotations(s, pose, world);
            pose.rotations[static_cast<size_t>(end)] =
                (world[static_cast<size_t>(s.parent(end))].inverse() * end_world).normalized();
        }
    }
}

}  // namespace mocapnav::synthesis
