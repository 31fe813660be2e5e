#include "render/mannequin.h"

#include <algorithm>
#include <cctype>
#include <string>

#include <Eigen/Geometry>

namespace mocapnav::render {
namespace {

bool IsAncestorOrSelf(const mocap::Skeleton& s, int ancestor, int j) {
    for (int a = j; a >= 0; a = s.parent(a)) {
        if (a == ancestor) return true;
    }
    return false;
}

// "LeftArm", "LHipJoint", "l_shoulder", "Left Thigh": left; the same for right; else neither.
int NameSide(const std::string& name) {
    std::string lower;
    for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower.find("left") != std::string::npos) return 1;
    if (lower.find("right") != std::string::npos) return 2;
    if (name.size() > 1 && std::isupper(static_cast<unsigned char>(name[1]))) {
        if (name[0] == 'L') return 1;
        if (name[0] == 'R') return 2;
    }
    if (lower.rfind("l_", 0) == 0) return 1;
    if (lower.rfind("r_", 0) == 0) return 2;
    return 0;
}

}  // namespace

Mannequin::Mannequin(const mocap::Skeleton& s, const mocap::BodyPartMap& parts, double unit_to_m) {
    using mocap::BodyPart;
    head_ = parts[BodyPart::kHead];
    head_end_ = parts.head_top;
    left_hip_ = parts[BodyPart::kLeftHip];
    right_hip_ = parts[BodyPart::kRightHip];
    const int spine = parts[BodyPart::kSpine];
    const std::array<int, 2> hips = {left_hip_, right_hip_};
    const std::array<int, 2> knees = {parts[BodyPart::kLeftKnee], parts[BodyPart::kRightKnee]};
    const std::array<int, 2> ankles = {parts[BodyPart::kLeftFoot], parts[BodyPart::kRightFoot]};
    auto length = [&](int j) { return s.offset(j).norm() * unit_to_m; };
    const double leg =
        0.5 * (length(knees[0]) + length(ankles[0]) + length(knees[1]) + length(ankles[1]));
    scale_ = std::clamp(leg / 0.85, 0.3, 3.0);
    const auto r = [&](double metres) { return static_cast<float>(metres * scale_); };

    // Side of every joint: its own name, else its parent's.
    std::vector<Side> side(static_cast<size_t>(s.num_joints()), Side::kCentre);
    for (int j = 0; j < s.num_joints(); ++j) {
        const int n = NameSide(s.name(j));
        side[static_cast<size_t>(j)] = n == 1   ? Side::kLeft
                                       : n == 2 ? Side::kRight
                                       : j > 0  ? side[static_cast<size_t>(s.parent(j))]
                                                : Side::kCentre;
    }
    for (int j = 1; j < s.num_joints(); ++j) {
        const int p = s.parent(j);
        if (length(j) < 0.01) continue;  // zero-length bones carry no shape
        if (p == head_) continue;        // the head is a sphere
        Bone b{p, j, r(0.04), r(0.04), side[static_cast<size_t>(j)]};
        bool leg_bone = false;
        for (int k = 0; k < 2; ++k) {
            if (!IsAncestorOrSelf(s, hips[static_cast<size_t>(k)], p)) continue;
            leg_bone = true;
            if (p == hips[static_cast<size_t>(k)])
                b.radius_from = r(0.075), b.radius_to = r(0.052);
            else if (p == knees[static_cast<size_t>(k)])
                b.radius_from = r(0.050), b.radius_to = r(0.038);
            else if (p == ankles[static_cast<size_t>(k)])
                b.radius_from = r(0.042), b.radius_to = r(0.032);
            else
                b.radius_from = r(0.030), b.radius_to = r(0.024);  // toes
        }
        if (!leg_bone) {
            if (IsAncestorOrSelf(s, j, head_)) {
                // The spine chain: trunk below the chest joint, neck above it.
                const bool trunk = IsAncestorOrSelf(s, j, spine);
                b.radius_from = b.radius_to = trunk ? r(0.105) : r(0.045);
                b.side = Side::kCentre;
            } else if (IsAncestorOrSelf(s, j, hips[0]) || IsAncestorOrSelf(s, j, hips[1])) {
                b.radius_from = b.radius_to = r(0.075);  // pelvis to hip joint
            } else {
                // Arms: count non-zero bones from the spine chain (clavicle 1, upper arm 2,
                // forearm 3, hand and fingers beyond).
                int depth = 0;
                for (int a = j; a >= 0 && !IsAncestorOrSelf(s, a, head_); a = s.parent(a)) {
                    depth += length(a) >= 0.01 ? 1 : 0;
                }
                if (depth == 1) {
                    b.radius_from = b.radius_to = r(0.05);
                    shoulders_.push_back(j);
                } else if (depth == 2)
                    b.radius_from = r(0.046), b.radius_to = r(0.037);
                else if (depth == 3)
                    b.radius_from = r(0.035), b.radius_to = r(0.028);
                else
                    b.radius_from = b.radius_to = r(0.026);
            }
        }
        bones_.push_back(b);
    }
    std::stable_sort(shoulders_.begin(), shoulders_.end(), [&](int a, int b) {
        return side[static_cast<size_t>(a)] == Side::kLeft &&
               side[static_cast<size_t>(b)] != Side::kLeft;
    });
}

Rgb Mannequin::Color(Side side, const std::optional<Rgb>& behaviour) const {
    if (behaviour) {
        const Rgb& c = *behaviour;
        if (side == Side::kLeft) return 0.55f * c;
        if (side == Side::kRight) return c;
        return 0.5f * c + Rgb(0.35f, 0.35f, 0.35f);
    }
    if (side == Side::kLeft) return {0.10f, 0.22f, 0.60f};
    if (side == Side::kRight) return {0.66f, 0.14f, 0.08f};
    return {0.62f, 0.60f, 0.56f};
}

void Mannequin::Pose(const Eigen::Matrix3Xd& joints, const std::optional<Rgb>& behaviour,
                     DynamicShapes& out) const {
    const auto at = [&](int j) { return Eigen::Vector3f(joints.col(j).cast<float>()); };
    const auto r = [&](double metres) { return static_cast<float>(metres * scale_); };
    for (const Bone& b : bones_) {
        out.capsules.push_back(
            {at(b.from), at(b.to), b.radius_from, b.radius_to, Color(b.side, behaviour)});
    }
    const Rgb centre = Color(Side::kCentre, behaviour);
    // Fill the torso across the hips and the shoulders.
    out.capsules.push_back({at(left_hip_), at(right_hip_), r(0.085), r(0.085), centre});
    if (shoulders_.size() >= 2) {
        out.capsules.push_back(
            {at(shoulders_.front()), at(shoulders_.back()), r(0.06), r(0.06), centre});
    }
    // Head: a sphere at the head's end site (the top of the skull is about 0.1 m above it),
    // and a nose pointing where the hips face.
    const Eigen::Vector3f head = at(head_);
    const Eigen::Vector3f head_centre =
        head_end_ >= 0 ? Eigen::Vector3f(0.35f * head + 0.65f * at(head_end_))
                       : Eigen::Vector3f(head + r(0.1) * (head - at(0)).normalized());
    out.spheres.push_back({head_centre, r(0.1), {0.80f, 0.76f, 0.70f}});
    Eigen::Vector3f right = at(right_hip_) - at(left_hip_);
    right.z() = 0;
    if (right.norm() > 1e-6f) {
        const Eigen::Vector3f forward = Eigen::Vector3f::UnitZ().cross(right.normalized());
        out.spheres.push_back(
            {head_centre + r(0.095) * forward - r(0.01) * Eigen::Vector3f::UnitZ(),
             r(0.03),
             {0.25f, 0.22f, 0.20f}});
    }
}

}  // namespace mocapnav::render
