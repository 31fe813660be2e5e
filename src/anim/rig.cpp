#include "anim/rig.h"

#include <cmath>

#include <fmt/format.h>

#include "core/convention.h"
#include "core/error.h"

namespace mocapnav::anim {
namespace {

using mocap::BodyPart;

std::string MirrorName(const std::string& n) {
    for (const auto& [a, b] : {std::pair<std::string, std::string>{"Left", "Right"},
                               {"Right", "Left"},
                               {"LHip", "RHip"},
                               {"RHip", "LHip"},
                               {"LThumb", "RThumb"},
                               {"RThumb", "LThumb"}}) {
        const size_t at = n.find(a);
        if (at != std::string::npos) return n.substr(0, at) + b + n.substr(at + a.size());
    }
    return n;
}

// Lowest foot point (ankle, toe, toe tip) over a sequence, file units.
double LowestFootPoint(const CharacterRig& rig, const std::vector<Pose>& poses) {
    double lowest = 1e300;
    Eigen::Matrix3Xd p;
    for (const Pose& pose : poses) {
        PoseJointPositions(*rig.skeleton, pose, p);
        for (int side = 0; side < 2; ++side)
            for (int j : rig.FootPoints(side)) lowest = std::min(lowest, p(1, j));
    }
    return lowest;
}

}  // namespace

std::vector<int> CharacterRig::FootPoints(int side) const {
    const auto k = static_cast<size_t>(side);
    std::vector<int> points = {ankle[k], toe[k]};
    for (int c : skeleton->Children(toe[k])) points.push_back(c);
    return points;
}

Eigen::Affine3d CharacterRig::SceneFromFile() const {
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.linear() = core::SceneFromYUp() * unit_to_m;
    return t;
}

std::string CharacterRig::ToString() const {
    return fmt::format("CharacterRig({}, leg {:.3f} m, {} upper-body joints)", skeleton->ToString(),
                       leg_length * unit_to_m, upper_body.size());
}

CharacterRig MakeRig(const mocap::Clip& character, const std::string& source) {
    CharacterRig rig;
    rig.skeleton = character.skeleton;
    rig.unit_to_m = character.unit_to_m;
    rig.parts = mocap::MapBodyParts(*rig.skeleton, source);
    const mocap::Skeleton& s = *rig.skeleton;
    rig.hip = {rig.parts[BodyPart::kLeftHip], rig.parts[BodyPart::kRightHip]};
    rig.knee = {rig.parts[BodyPart::kLeftKnee], rig.parts[BodyPart::kRightKnee]};
    rig.ankle = {rig.parts[BodyPart::kLeftFoot], rig.parts[BodyPart::kRightFoot]};
    rig.toe = {rig.parts[BodyPart::kLeftToe], rig.parts[BodyPart::kRightToe]};
    rig.leg_length = 0.5 * (s.offset(rig.knee[0]).norm() + s.offset(rig.ankle[0]).norm() +
                            s.offset(rig.knee[1]).norm() + s.offset(rig.ankle[1]).norm());
    rig.mirror.resize(static_cast<size_t>(s.num_joints()));
    for (int j = 0; j < s.num_joints(); ++j) {
        const int m = s.Find(MirrorName(s.name(j)));
        rig.mirror[static_cast<size_t>(j)] = m >= 0 ? m : j;
    }
    // The upper body: the subtree below the root that holds the spine joint.
    int top = rig.parts[BodyPart::kSpine];
    while (s.parent(top) > 0) top = s.parent(top);
    for (int j = 0; j < s.num_joints(); ++j) {
        for (int a = j; a > 0; a = s.parent(a)) {
            if (a == top) {
                rig.upper_body.push_back(j);
                break;
            }
        }
    }
    return rig;
}

bool CanDrive(const CharacterRig& rig, const mocap::Skeleton& source, std::string* why) {
    const mocap::Skeleton& c = *rig.skeleton;
    if (source.num_joints() != c.num_joints() || source.parents() != c.parents()) {
        if (why)
            *why = fmt::format("{} joints in another tree (the character has {})",
                               source.num_joints(), c.num_joints());
        return false;
    }
    for (int j = 1; j < c.num_joints(); ++j) {
        const double a = c.offset(j).norm(), b = source.offset(j).norm();
        if (a < 1e-6 || b < 1e-6) continue;
        const double angle =
            std::acos(std::clamp(c.offset(j).dot(source.offset(j)) / (a * b), -1.0, 1.0)) * 180 /
            M_PI;
        if (angle > 30) {
            if (why)
                *why = fmt::format(
                    "its rest bone '{}' points {:.0f} degrees away from the character's",
                    source.name(j), angle);
            return false;
        }
    }
    return true;
}

std::vector<std::array<bool, 2>> DetectContacts(const CharacterRig& rig,
                                                const std::vector<Pose>& poses, double fps) {
    const double near_floor = 0.05 / rig.unit_to_m, slow = 0.4 / rig.unit_to_m;
    const int n = static_cast<int>(poses.size());
    std::vector<Eigen::Matrix3Xd> p(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f)
        PoseJointPositions(*rig.skeleton, poses[static_cast<size_t>(f)], p[static_cast<size_t>(f)]);
    std::vector<std::array<bool, 2>> c(static_cast<size_t>(n), {false, false});
    for (int side = 0; side < 2; ++side) {
        const int ankle = rig.ankle[static_cast<size_t>(side)],
                  toe = rig.toe[static_cast<size_t>(side)];
        double ankle_floor = 1e300, toe_floor = 1e300;
        for (const auto& q : p) {
            ankle_floor = std::min(ankle_floor, q(1, ankle));
            toe_floor = std::min(toe_floor, q(1, toe));
        }
        for (int f = 0; f < n; ++f) {
            const auto& q = p[static_cast<size_t>(f)];
            const int g = std::min(n - 1, f + 1), h = std::max(0, f - 1);
            Eigen::Vector3d v =
                (p[static_cast<size_t>(g)].col(toe) - p[static_cast<size_t>(h)].col(toe)) * fps /
                std::max(1, g - h);
            v.y() = 0;
            const bool low =
                q(1, ankle) < ankle_floor + near_floor || q(1, toe) < toe_floor + near_floor;
            c[static_cast<size_t>(f)][static_cast<size_t>(side)] = low && v.norm() < slow;
        }
        // Drop flickers: runs shorter than 3 frames flip to their surroundings.
        for (int f = 0; f < n;) {
            int e = f;
            while (e + 1 < n && c[static_cast<size_t>(e + 1)][static_cast<size_t>(side)] ==
                                    c[static_cast<size_t>(f)][static_cast<size_t>(side)])
                ++e;
            if (e - f + 1 < 3 && f > 0 && e + 1 < n) {
                for (int k = f; k <= e; ++k)
                    c[static_cast<size_t>(k)][static_cast<size_t>(side)] =
                        !c[static_cast<size_t>(k)][static_cast<size_t>(side)];
            }
            f = e + 1;
        }
    }
    return c;
}

SourceMotion Retarget(const CharacterRig& rig, const mocap::Clip& clip, const std::string& label) {
    std::string why;
    if (!CanDrive(rig, *clip.skeleton, &why))
        throw core::InputError({clip.name}, "cannot drive the character: " + why);
    SourceMotion m;
    m.clip = clip.name;
    m.label = label;
    m.fps = clip.fps();
    const mocap::Skeleton& s = *clip.skeleton;
    const double source_leg = 0.5 * (s.offset(rig.knee[0]).norm() + s.offset(rig.ankle[0]).norm() +
                                     s.offset(rig.knee[1]).norm() + s.offset(rig.ankle[1]).norm());
    // Source file units -> character file units, and the leg-length ratio for strides.
    const double scale = (clip.unit_to_m / rig.unit_to_m) * (rig.leg_length * rig.unit_to_m) /
                         (source_leg * clip.unit_to_m);
    m.poses.resize(static_cast<size_t>(clip.num_frames()));
    for (int f = 0; f < clip.num_frames(); ++f) {
        Pose p = PoseFromChannels(s, clip.row(f));
        p.root_position *= scale;
        m.poses[static_cast<size_t>(f)] = std::move(p);
    }
    const double floor = LowestFootPoint(rig, m.poses);
    for (Pose& p : m.poses) p.root_position.y() -= floor;
    m.contacts = DetectContacts(rig, m.poses, m.fps);
    return m;
}

SourceMotion Mirror(const CharacterRig& rig, const SourceMotion& motion) {
    SourceMotion m = motion;
    m.mirrored = !motion.mirrored;
    m.clip = motion.clip;
    for (size_t f = 0; f < motion.poses.size(); ++f) {
        const Pose& src = motion.poses[f];
        Pose& dst = m.poses[f];
        dst.root_position =
            Eigen::Vector3d(-src.root_position.x(), src.root_position.y(), src.root_position.z());
        for (size_t j = 0; j < src.rotations.size(); ++j) {
            const Eigen::Quaterniond& q = src.rotations[static_cast<size_t>(rig.mirror[j])];
            dst.rotations[j] =
                Eigen::Quaterniond(q.w(), q.x(), -q.y(), -q.z());  // reflect across x = 0
        }
        m.contacts[f] = {motion.contacts[f][1], motion.contacts[f][0]};
    }
    return m;
}

double HeadTopHeight(const CharacterRig& rig, const Pose& pose) {
    Eigen::Matrix3Xd p;
    PoseJointPositions(*rig.skeleton, pose, p);
    const int head = rig.parts[mocap::BodyPart::kHead];
    if (rig.parts.head_top >= 0 &&
        (p.col(rig.parts.head_top) - p.col(head)).norm() * rig.unit_to_m >= 0.05) {
        return p(1, rig.parts.head_top) + rig.head_radius_m / rig.unit_to_m;
    }
    return p(1, head) + 2 * rig.head_radius_m / rig.unit_to_m;
}

}  // namespace mocapnav::anim
