#include "synthesis/passes/foot_clearance.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "anim/body_capsules.h"
#include "anim/pose.h"
#include "anim/sequence_smoothing.h"
#include "anim/two_bone_ik.h"
#include "synthesis/passes/foot_ik.h"
#include "synthesis/passes/obstacle_distance.h"

namespace mocapnav::synthesis {
namespace {

// The balls along one foot's bones (scene frame).
class FootBalls {
  public:
    FootBalls(const CharacterRig& rig, int side) : rig_(rig) {
        const std::vector<int> foot = rig.FootPoints(side);
        auto in_foot = [&](int j) { return std::find(foot.begin(), foot.end(), j) != foot.end(); };
        for (const BodyCapsule& c : BodyCapsules(rig))
            if (in_foot(c.from) && in_foot(c.to)) bones_.push_back(c);
    }
    std::vector<Ball> At(const Eigen::Matrix3Xd& p) const {
        std::vector<Ball> b;
        for (const BodyCapsule& c : bones_)
            for (double u = 0; u <= 1.0; u += 0.25)
                b.push_back(
                    {ScenePoint(rig_, (1 - u) * p.col(c.from) + u * p.col(c.to)), c.radius_m});
        return b;
    }

  private:
    const CharacterRig& rig_;
    std::vector<BodyCapsule> bones_;
};

// Per frame, the move each frame needs, spread to `ease` frames either side and eased there:
// each frame takes the longest of its neighbours' moves, scaled down with their distance.
std::vector<Eigen::Vector3d> Eased(const std::vector<Eigen::Vector3d>& need, int ease) {
    const int n = static_cast<int>(need.size());
    std::vector<Eigen::Vector3d> out(need.size(), Eigen::Vector3d::Zero());
    for (int k = 0; k < n; ++k) {
        if (need[static_cast<size_t>(k)].isZero()) continue;
        for (int j = std::max(0, k - ease); j <= std::min(n - 1, k + ease); ++j) {
            const Eigen::Vector3d v =
                need[static_cast<size_t>(k)] * (1 - SmoothStep(std::abs(j - k) / (ease + 1.0)));
            if (v.norm() > out[static_cast<size_t>(j)].norm()) out[static_cast<size_t>(j)] = v;
        }
    }
    return out;
}

}  // namespace

FootClearanceReport KeepFeetClear(const CharacterRig& rig, const scene::Scene& scene,
                                  std::vector<SynthFrame>& frames, int ease_frames,
                                  double margin_m) {
    FootClearanceReport report;
    const size_t n = frames.size();
    const std::array<FootBalls, 2> feet = {FootBalls(rig, 0), FootBalls(rig, 1)};
    std::vector<char> moved(n, 0);
    std::vector<Eigen::Matrix3Xd> p(n);
    std::vector<Eigen::Quaterniond> world;
    const ObstacleIndex index(scene);
    // Twice: the leg's IK approaches a far target softly, short of it. One leg's IK moves
    // nothing of the other's, so both feet are measured from one FK pass.
    for (int pass = 0; pass < 2; ++pass) {
        std::array<std::vector<Eigen::Vector3d>, 2> move;
        bool any = false;
        for (size_t f = 0; f < n; ++f) PoseJointPositions(*rig.skeleton, frames[f].pose, p[f]);
        for (int side = 0; side < 2; ++side) {
            std::vector<Eigen::Vector3d> need(n);
            for (size_t f = 0; f < n; ++f) {
                const std::vector<Ball> balls = feet[static_cast<size_t>(side)].At(p[f]);
                Eigen::Vector3d lo = balls.front().center, hi = lo;
                for (const Ball& b : balls) {
                    lo = lo.cwiseMin(b.center);
                    hi = hi.cwiseMax(b.center);
                }
                // Within a ball's radius, the margin and the few cm the escape may move it.
                need[f] = SidewaysEscape(index, index.Near(lo, hi, 0.1 + margin_m + 0.2), balls,
                                         margin_m);
            }
            move[static_cast<size_t>(side)] = Eased(need, ease_frames);
            any = any || std::any_of(need.begin(), need.end(),
                                     [](const Eigen::Vector3d& v) { return !v.isZero(); });
        }
        if (!any) break;
        for (size_t f = 0; f < n; ++f) {
            for (int side = 0; side < 2; ++side) {
                const Eigen::Vector3d& m = move[static_cast<size_t>(side)][f];
                if (m.isZero()) continue;
                const int ankle = rig.ankle[static_cast<size_t>(side)];
                PoseJointRotations(*rig.skeleton, frames[f].pose, world);
                const Eigen::Quaterniond keep = world[static_cast<size_t>(ankle)];
                SolveLegIk(rig, frames[f].pose, side, p[f].col(ankle) + FileMove(rig, m), 1.0,
                           &keep);
                moved[f] = 1;
                report.largest_move_m = std::max(report.largest_move_m, m.norm());
            }
        }
    }
    report.frames_moved = static_cast<int>(std::count(moved.begin(), moved.end(), 1));
    return report;
}

}  // namespace mocapnav::synthesis
