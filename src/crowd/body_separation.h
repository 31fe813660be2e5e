#pragma once
// The check that many characters' whole bodies, not only their reduced models, keep apart:
// every pair's capsules at every frame of the scene's common timeline.

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace mocapnav::crowd {

struct Capsule {
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
    double radius_m = 0.05;
};

// A body's own frame at timeline frame `frame`, for a motion of `frames` frames that starts at
// timeline frame `first`: its first before then, its last after it ends, or -1 once it has
// left (`leaves`).
int LocalFrame(int frame, int first, int frames, bool leaves);

// One character's body on the common timeline: its poses from `first_frame` on; before it
// the first pose (standing at its start), after them the last (arrived), or none once it has
// left.
struct BodyTrack {
    std::string name;
    std::vector<std::vector<Capsule>> poses;  // at least one
    int first_frame = 0;
    bool leaves = false;  // gone after its last pose
    // Its capsules at `frame`, or null once it has left.
    const std::vector<Capsule>* At(int frame) const;
};

struct SeparationReport {
    // The smallest gap between two characters' capsules (negative where they overlap), the
    // pair and the frame.
    double min_m = std::numeric_limits<double>::infinity();
    int a = -1, b = -1, frame = -1;
    // Runs of frames in which a pair's gap was under the margin.
    struct Run {
        int a = -1, b = -1, first_frame = 0, last_frame = 0;
        double min_m = 0;
    };
    std::vector<Run> under_margin;
    long pairs_measured = 0;  // pair-frames whose bounding spheres came within the margin
};

// The gap between two capsules (their segments' distance less both radii).
double CapsuleGap(const Capsule& x, const Capsule& y);

// Every pair of bodies at every frame of [0, frames).
SeparationReport CheckSeparation(const std::vector<BodyTrack>& bodies, int frames, double margin_m);

}  // namespace mocapnav::crowd
