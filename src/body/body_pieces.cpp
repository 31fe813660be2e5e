#include "body/body_pieces.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>

#include "core/error.h"
#include "mocap/joint_names.h"

namespace mocapnav::body {
namespace {

using mocap::BodyPart;

int CommonAncestor(const mocap::Skeleton& s, int a, int b) {
    for (int x = a; x >= 0; x = s.parent(x)) {
        if (s.IsAncestorOrSelf(x, b)) return x;
    }
    return 0;
}

// The side a joint's name says (mocap's reading of names: "LeftArm", "UpperLeg_L", "lfemur").
Side NameSide(const std::string& name) {
    switch (mocap::NameSide(name)) {
        case mocap::Side::kLeft:
            return Side::kLeft;
        case mocap::Side::kRight:
            return Side::kRight;
        default:
            return Side::kCentre;
    }
}

std::string Lower(const std::string& name) {
    std::string lower;
    for (char c : name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return lower;
}

bool Has(const std::string& lower, std::initializer_list<const char*> words) {
    for (const char* w : words) {
        if (lower.find(w) != std::string::npos) return true;
    }
    return false;
}

// Sizes a skeleton's bones: the radii (m, before scaling) and region of the bone p -> j.
class PieceSizer {
  public:
    PieceSizer(const mocap::Skeleton& s, const mocap::BodyPartMap& parts) : s_(s), parts_(parts) {
        hips_ = {parts[BodyPart::kLeftHip], parts[BodyPart::kRightHip]};
        knees_ = {parts[BodyPart::kLeftKnee], parts[BodyPart::kRightKnee]};
        ankles_ = {parts[BodyPart::kLeftFoot], parts[BodyPart::kRightFoot]};
    }

    // False for bones that carry no piece of their own: the head's (one piece), and those
    // above the pelvis (a root at the floor's origin, as Bandai's joint_Root).
    bool Size(int p, int j, BodyPiece& piece, const std::vector<double>& length) const {
        const int head = parts_[BodyPart::kHead];
        if (p == head || !s_.IsAncestorOrSelf(parts_[BodyPart::kPelvis], p)) return false;
        for (int k = 0; k < 2; ++k) {
            if (s_.IsAncestorOrSelf(hips_[static_cast<size_t>(k)], p))
                return LegPiece(p, static_cast<size_t>(k), piece);
        }
        if (s_.IsAncestorOrSelf(j, head)) {
            // The spine chain: the trunk up to the chest joint, then narrowing to the neck.
            const bool trunk = s_.IsAncestorOrSelf(j, parts_[BodyPart::kSpine]);
            piece.side = Side::kCentre;
            return trunk       ? Set(piece, Region::kTorso, 0.11, 0.11)
                   : j == head ? Set(piece, Region::kTorso, 0.05, 0.05)
                               : Set(piece, Region::kTorso, 0.10, 0.05);
        }
        if (s_.IsAncestorOrSelf(j, hips_[0]) || s_.IsAncestorOrSelf(j, hips_[1]))
            return Set(piece, Region::kTorso, 0.08, 0.08);  // pelvis to hip joint
        return ArmPiece(p, j, piece, length);
    }

  private:
    // An ankle about 7 cm across, as measured ones are: a walk's swing foot passes the other
    // ankle within a few centimetres.
    bool LegPiece(int p, size_t side, BodyPiece& piece) const {
        if (p == hips_[side]) return Set(piece, Region::kThigh, 0.078, 0.054);
        if (p == knees_[side]) return Set(piece, Region::kShin, 0.052, 0.036);
        if (p == ankles_[side]) return Set(piece, Region::kFoot, 0.038, 0.031);
        return Set(piece, Region::kFoot, 0.031, 0.025);  // toes
    }

    // An arm's bone by its joint's name where that says (LeftForeArm, LowerArm_L, Hand_L),
    // else by the bones counted from the spine chain (clavicle, upper arm, forearm, hand).
    bool ArmPiece(int p, int j, BodyPiece& piece, const std::vector<double>& length) const {
        const std::string name = Lower(s_.name(p));
        const int head = parts_[BodyPart::kHead];
        const bool from_spine = s_.IsAncestorOrSelf(p, head);
        if (!from_spine) {
            if (Has(name, {"hand", "wrist", "finger", "thumb", "index", "pinky", "carpal"}))
                return Set(piece, Region::kHand, 0.024, 0.022);
            if (Has(name, {"forearm", "lowerarm", "elbow"}))
                return Set(piece, Region::kForearm, 0.036, 0.028);
            if (Has(name, {"shoulder", "clavicle", "collar"}))
                return Set(piece, Region::kTorso, 0.055, 0.05);
            if (Has(name, {"arm"})) return Set(piece, Region::kUpperArm, 0.047, 0.038);
        }
        int depth = 0;
        for (int a = j; a >= 0 && !s_.IsAncestorOrSelf(a, head); a = s_.parent(a))
            depth += length[static_cast<size_t>(a)] >= 0.01 ? 1 : 0;
        if (depth <= 1) return Set(piece, Region::kTorso, 0.055, 0.05);
        if (depth == 2) return Set(piece, Region::kUpperArm, 0.047, 0.038);
        if (depth == 3) return Set(piece, Region::kForearm, 0.036, 0.028);
        return Set(piece, Region::kHand, 0.024, 0.022);
    }

    static bool Set(BodyPiece& p, Region region, double ra, double rb) {
        p.region = region;
        p.radius_a = ra;
        p.radius_b = rb;
        return true;
    }
    const mocap::Skeleton& s_;
    const mocap::BodyPartMap& parts_;
    std::array<int, 2> hips_{}, knees_{}, ankles_{};
};

}  // namespace

int BoneDistance(const std::vector<int>& parents, int a, int b) {
    int steps_a = 0;
    for (int x = a; x >= 0; x = parents[static_cast<size_t>(x)], ++steps_a) {
        int steps_b = 0;
        for (int y = b; y >= 0; y = parents[static_cast<size_t>(y)], ++steps_b) {
            if (x == y) return steps_a + steps_b;
        }
    }
    return std::numeric_limits<int>::max();
}

std::string RegionName(Region region) {
    static const char* const kNames[] = {"torso", "head",  "upper_arm", "forearm",
                                         "hand",  "thigh", "shin",      "foot"};
    return kNames[static_cast<int>(region)];
}

double RoundConeDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b, double ra, double rb) {
    // The round cone is the union of spheres along ab with radii linear in between; for the
    // gentle tapers of limbs the distance to the nearest of those spheres is close enough.
    const Eigen::Vector3d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 1e-12 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm() - (ra + t * (rb - ra));
}

namespace {

// What the planner needs of every joint: its bone's length in the bind pose and its side.
struct JointFacts {
    std::vector<double> length;
    std::vector<Side> side;
};

JointFacts MeasureJoints(const mocap::Skeleton& s, const mocap::JointTransforms& bind) {
    const auto n = static_cast<size_t>(s.num_joints());
    JointFacts f{std::vector<double>(n, 0), std::vector<Side>(n, Side::kCentre)};
    for (int j = 1; j < s.num_joints(); ++j) {
        const auto jj = static_cast<size_t>(j);
        f.length[jj] = (bind.position.col(j) - bind.position.col(s.parent(j))).norm();
        const Side named = NameSide(s.name(j));
        f.side[jj] = named != Side::kCentre ? named : f.side[static_cast<size_t>(s.parent(j))];
    }
    return f;
}

// A foot no thicker than its joints stand above the floor, less 4 mm for the contour's error
// and the smooth union's swell: a sole on the floor, not in it.
void FitSole(BodyPiece& piece, const std::vector<double>& standing) {
    if (piece.region != Region::kFoot || standing.empty()) return;
    constexpr double kThinnest = 0.008, kMeshError = 0.004;
    const auto fit = [&](double radius, int joint) {
        return std::min(radius,
                        std::max(kThinnest, standing[static_cast<size_t>(joint)] - kMeshError));
    };
    piece.radius_a = fit(piece.radius_a, piece.from);
    piece.radius_b = fit(piece.radius_b, piece.to);
}

// The head: a sphere between the head joint and the top of the skull, and a nose that shows
// where the body faces (forward: up crossed with the hips' left-to-right).
void AddHead(const mocap::BodyPartMap& parts, const mocap::JointTransforms& bind, double k,
             std::vector<BodyPiece>& pieces) {
    const auto at = [&](int j) { return Eigen::Vector3d(bind.position.col(j)); };
    const int head = parts[BodyPart::kHead];
    const Eigen::Vector3d centre =
        parts.head_top >= 0 ? Eigen::Vector3d(0.35 * at(head) + 0.65 * at(parts.head_top))
                            : Eigen::Vector3d(at(head) + 0.1 * k * (at(head) - at(0)).normalized());
    pieces.push_back(
        {centre, centre, 0.1 * k, 0.1 * k, head, head, head, Region::kHead, Side::kCentre});
    Eigen::Vector3d right = at(parts[BodyPart::kRightHip]) - at(parts[BodyPart::kLeftHip]);
    right.z() = 0;
    if (right.norm() < 1e-6) return;
    const Eigen::Vector3d nose = centre +
                                 0.095 * k * Eigen::Vector3d::UnitZ().cross(right.normalized()) -
                                 0.01 * k * Eigen::Vector3d::UnitZ();
    pieces.push_back(
        {nose, nose, 0.028 * k, 0.028 * k, head, head, head, Region::kHead, Side::kCentre});
}

}  // namespace

BodyPlan PlanBody(const mocap::Skeleton& s, const mocap::BodyPartMap& parts,
                  const mocap::JointTransforms& bind, const std::vector<double>& standing) {
    const auto at = [&](int j) { return Eigen::Vector3d(bind.position.col(j)); };
    const JointFacts facts = MeasureJoints(s, bind);
    const auto len = [&](BodyPart part) { return facts.length[static_cast<size_t>(parts[part])]; };
    const double leg = 0.5 * (len(BodyPart::kLeftKnee) + len(BodyPart::kLeftFoot) +
                              len(BodyPart::kRightKnee) + len(BodyPart::kRightFoot));
    BodyPlan plan;
    plan.bind = bind;
    plan.parents = s.parents();
    plan.scale = std::clamp(leg / 0.85, 0.3, 3.0);
    const double k = plan.scale;
    const PieceSizer sizer(s, parts);
    std::vector<int> shoulders;
    for (int j = 1; j < s.num_joints(); ++j) {
        const int p = s.parent(j);
        if (facts.length[static_cast<size_t>(j)] < 0.01) continue;  // zero-length: nothing
        BodyPiece piece{
            at(p), at(j), 0, 0, p, p, j, Region::kTorso, facts.side[static_cast<size_t>(j)]};
        if (!sizer.Size(p, j, piece, facts.length)) continue;
        if (piece.region == Region::kUpperArm) shoulders.push_back(p);
        piece.radius_a *= k;
        piece.radius_b *= k;
        FitSole(piece, standing);
        // A bone to an End Site (toe tips, finger tips) ends at the site, not a radius beyond.
        if (s.is_end_site(j)) {
            const Eigen::Vector3d along = piece.b - piece.a;
            piece.b -= std::min(piece.radius_b, 0.5 * along.norm()) * along.normalized();
        }
        plan.pieces.push_back(piece);
    }
    const auto line = [&](int a, int b, double r) {
        plan.pieces.push_back({at(a), at(b), r * k, r * k, CommonAncestor(s, a, b), a, b,
                               Region::kTorso, Side::kCentre});
    };
    // The torso filled across the hips and the shoulders (left first, then right).
    line(parts[BodyPart::kLeftHip], parts[BodyPart::kRightHip], 0.088);
    std::stable_sort(shoulders.begin(), shoulders.end(), [&](int a, int b) {
        return facts.side[static_cast<size_t>(a)] == Side::kLeft &&
               facts.side[static_cast<size_t>(b)] != Side::kLeft;
    });
    if (shoulders.size() >= 2) line(shoulders.front(), shoulders.back(), 0.065);
    AddHead(parts, bind, k, plan.pieces);
    return plan;
}

std::vector<double> StandingHeights(const mocap::Clip& clip) {
    const mocap::JointPositions joints = mocap::ComputeJointPositions(clip);
    std::vector<double> out(static_cast<size_t>(joints.num_joints()), 0);
    std::vector<double> h(static_cast<size_t>(joints.num_frames()));
    for (int j = 0; j < joints.num_joints() && !h.empty(); ++j) {
        for (int f = 0; f < joints.num_frames(); ++f)
            h[static_cast<size_t>(f)] = joints.Height(f, j);
        out[static_cast<size_t>(j)] = *std::min_element(h.begin(), h.end());
    }
    return out;
}

mocap::JointTransforms ComputeBindPose(const mocap::Skeleton& s, const mocap::BodyPartMap& parts,
                                       const Eigen::Affine3d& scene_from_file,
                                       const double* first_row) {
    const std::vector<double> rest(static_cast<size_t>(s.num_channels()), 0.0);
    mocap::JointTransforms bind;
    mocap::ComputeFrameTransforms(s, rest.data(), scene_from_file, bind);
    const auto z = [&](BodyPart part) { return bind.position(2, parts[part]); };
    const double feet = 0.5 * (z(BodyPart::kLeftFoot) + z(BodyPart::kRightFoot));
    const double hips = 0.5 * (z(BodyPart::kLeftHip) + z(BodyPart::kRightHip));
    // Standing: the head well above the hips, the hips well above the feet.
    const bool stands = z(BodyPart::kHead) - hips > 0.3 && hips - feet > 0.4;
    if (!stands && first_row) mocap::ComputeFrameTransforms(s, first_row, scene_from_file, bind);
    return bind;
}

}  // namespace mocapnav::body
