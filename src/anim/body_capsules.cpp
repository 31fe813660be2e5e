#include "anim/body_capsules.h"

#include <algorithm>

namespace mocapnav::anim {

std::vector<BodyCapsule> BodyCapsules(const CharacterRig& rig) {
    const mocap::Skeleton& s = *rig.skeleton;
    std::vector<BodyCapsule> out;
    auto in_leg = [&](int j) {
        for (int side = 0; side < 2; ++side) {
            for (int a = j; a >= 0; a = s.parent(a)) {
                if (a == rig.hip[static_cast<size_t>(side)]) return true;
            }
        }
        return false;
    };
    const int spine = rig.parts[mocap::BodyPart::kSpine], head = rig.parts[mocap::BodyPart::kHead];
    for (int j = 1; j < s.num_joints(); ++j) {
        const int p = s.parent(j);
        if (s.offset(j).norm() * rig.unit_to_m < 0.02) continue;  // zero-length bones add nothing
        double r = 0.045;                                         // arms and hands
        if (in_leg(j)) r = j == rig.toe[0] || j == rig.toe[1] || s.is_end_site(j) ? 0.035 : 0.055;
        const bool trunk =
            std::find(rig.upper_body.begin(), rig.upper_body.end(), j) != rig.upper_body.end() &&
            (j == spine || p == 0 || s.Children(p).size() > 1 || j == s.parent(spine));
        if (trunk && !in_leg(j)) r = 0.10;
        if (p == head || j == head) r = j == head ? 0.05 : rig.head_radius_m;
        out.push_back({p, j, r});
    }
    return out;
}

}  // namespace mocapnav::anim
