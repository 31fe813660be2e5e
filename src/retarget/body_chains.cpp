#include "retarget/body_chains.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "core/error.h"
#include "mocap/structural_mapping.h"

namespace mocapnav::retarget {
namespace {

using Eigen::Vector3d;
using mocap::BodyPart;

bool IsAncestor(const mocap::Skeleton& s, int ancestor, int j) {
    for (; j >= 0; j = s.parent(j))
        if (j == ancestor) return true;
    return false;
}

// From j down to a leaf along the children of greatest remaining length.
std::vector<int> LongestPath(const mocap::Skeleton& s, int j, double* length) {
    std::vector<double> below(static_cast<size_t>(s.num_joints()), 0.0);
    std::vector<int> next(static_cast<size_t>(s.num_joints()), -1);
    for (int k = s.num_joints() - 1; k > j; --k) {  // children after parents
        if (!IsAncestor(s, j, k)) continue;
        const int p = s.parent(k);
        const double via = s.offset(k).norm() + below[static_cast<size_t>(k)];
        if (via > below[static_cast<size_t>(p)] || next[static_cast<size_t>(p)] < 0) {
            below[static_cast<size_t>(p)] = via;
            next[static_cast<size_t>(p)] = k;
        }
    }
    std::vector<int> path{j};
    while (next[static_cast<size_t>(path.back())] >= 0)
        path.push_back(next[static_cast<size_t>(path.back())]);
    if (length) *length = below[static_cast<size_t>(j)];
    return path;
}

// Whether a joint's name says forearm (elbow), in the words of the usual conventions.
bool NamesForearm(const std::string& name) {
    std::string n;
    for (char ch : name) n += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    for (const char* w : {"forearm", "lowerarm", "lowarm", "radius", "elbow", "arm2"})
        if (n.find(w) != std::string::npos) return true;
    return false;
}

ArmChain SplitArm(const mocap::Skeleton& s, const std::vector<int>& chain, double length) {
    // Joints reached by a segment of (almost) no length are roll or helper joints: skip them.
    std::vector<int> key{chain[0]};
    for (size_t i = 1; i < chain.size(); ++i)
        if (s.offset(chain[i]).norm() > 0.02 * length) key.push_back(chain[i]);
    ArmChain arm;
    if (key.size() < 3) return arm;
    auto seg = [&](size_t i) { return s.offset(key[i + 1]).norm(); };  // key[i] -> key[i+1]
    // The elbow by name where the name says so (a clavicle can be as long as a forearm, as
    // in the CMU skeletons), else the end of the two longest consecutive segments.
    size_t best = key.size();
    for (size_t i = 1; i + 1 < key.size() && best == key.size(); ++i)
        if (NamesForearm(s.name(key[i]))) best = i - 1;
    if (best == key.size()) {
        best = 0;
        for (size_t i = 0; i + 2 < key.size(); ++i)
            if (seg(i) + seg(i + 1) > seg(best) + seg(best + 1)) best = i;
    }
    arm.shoulder = key[best];
    arm.elbow = key[best + 1];
    arm.wrist = key[best + 2];
    if (best > 0) arm.clavicle = key[best - 1];
    if (best + 3 < key.size()) arm.hand_end = key[best + 3];
    return arm;
}

}  // namespace

BodyChains FindBodyChains(const mocap::Skeleton& s, const mocap::BodyPartMap& parts,
                          const Eigen::Matrix3d& scene_from_file, const std::string& source) {
    BodyChains c;
    const int pelvis = parts[BodyPart::kPelvis], chest = parts[BodyPart::kSpine],
              head = parts[BodyPart::kHead];
    for (int j = head; j >= 0; j = s.parent(j)) {
        c.spine.push_back(j);
        if (j == pelvis) break;
    }
    std::reverse(c.spine.begin(), c.spine.end());
    const auto at = std::find(c.spine.begin(), c.spine.end(), chest);
    if (c.spine.front() != pelvis || at == c.spine.end()) {
        throw core::InputError({source}, fmt::format("the head '{}' is not below the pelvis '{}' "
                                                     "through the spine '{}' in the joint tree",
                                                     s.name(head), s.name(pelvis), s.name(chest)));
    }
    c.chest = static_cast<int>(at - c.spine.begin());

    const std::vector<Vector3d> rest = mocap::RestPositions(s);
    auto scene = [&](int j) -> Vector3d { return scene_from_file * rest[static_cast<size_t>(j)]; };
    Vector3d left = scene(parts[BodyPart::kLeftHip]) - scene(parts[BodyPart::kRightHip]);
    left.z() = 0;
    if (left.norm() < 1e-9) left = Vector3d::UnitX();
    c.left = left.normalized();
    c.forward = c.left.cross(Vector3d::UnitZ());

    // Arms: per side, the longest branch off the spine above the pelvis that ends on that side.
    std::array<double, 2> best_length{0, 0};
    for (size_t i = 1; i < c.spine.size(); ++i) {
        for (int child : s.Children(c.spine[i])) {
            if (std::find(c.spine.begin(), c.spine.end(), child) != c.spine.end()) continue;
            double length = 0;
            const std::vector<int> path = LongestPath(s, child, &length);
            const double side = (scene(path.back()) - scene(c.spine[i])).dot(c.left);
            if (std::abs(side) < 0.15 * length) continue;  // a neck, jaw or tail, not an arm
            const size_t k = side > 0 ? 0 : 1;
            if (length <= best_length[k]) continue;
            const ArmChain arm = SplitArm(s, path, length);
            if (!arm.found()) continue;
            best_length[k] = length;
            c.arm[k] = arm;
        }
    }
    return c;
}

}  // namespace mocapnav::retarget
