#pragma once
// Segmentation of a planned path (paper Sec. 6.2, Fig. 11): cut where the box heights change
// strongly, extend each cut by a margin of frames before and after (the transition), and
// classify each piece against the motion database.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "motiondb/behaviour.h"
#include "motiondb/behaviour_classifier.h"
#include "planner/path_postprocess.h"

namespace mocapnav::segment {

struct SegmentationParams {
    // A height changing faster than this (m/s, any box) is a strong change. The planner's
    // boxes rise and sink at up to 1.2-1.5 m/s at an obstacle and not at all elsewhere.
    double change_rate_mps = 0.2;
    // Frames added before and after each event, in seconds (the paper's n frames): chosen so
    // that an event segment spans about the database's 2 s windows (see bench/segment_bench).
    double margin_s = 0.5;
    double neutral_tolerance_m = 0.02;  // heights this close to neutral count as neutral
    std::string ToString() const;
};

// A range of path frames [first, last]; events are the pieces around height changes.
struct PathSegment {
    int first = 0, last = 0;
    bool event = false;
    int peak = -1;  // middle of the event frames farthest from the neutral heights
};

// Segments covering every frame in order. `heights` holds one row per frame, 5 columns.
std::vector<PathSegment> SegmentPath(const std::vector<planner::PathSample>& path,
                                     const planner::BoxHeights& neutral, double fps,
                                     const SegmentationParams& params);

// The parameters a controller takes from its piece of path.
struct SegmentParams {
    double duration_s = 0;
    double length_m = 0;
    double speed_mps = 0;      // linear velocity
    double turn_rate_dps = 0;  // angular velocity, left positive
    double jump_height_m = 0;  // largest rise of the feet box above neutral
    double bend_depth_m = 0;   // largest drop of the highest (head) box below neutral
    double obstacle_s_m = 0;   // arc length of the event's peak: where the obstacle is
    double obstacle_t_s = 0;
};

struct ClassifiedSegment {
    PathSegment range;
    std::string label;  // walk, run, jump, bend or crawl
    motiondb::Behaviour behaviour() const { return motiondb::BehaviourOf(label); }
    // The vote among the labels the segment's kind allows (events: jump, bend, crawl;
    // locomotion: walk, run), and the unconstrained vote among all examples, for reports.
    motiondb::Classification classification;
    motiondb::Classification unconstrained;
    bool beyond_reject = false;  // farther from every allowed example than the reject distance
    SegmentParams params;
};

// The labels a segment may take. Segmentation says whether the boxes had to leave their neutral
// heights (an event) or not (locomotion: walk or run), and the planner's height hints say how:
// raised (a jump), laid down to the crawl posture (a crawl: the character must go where the
// boxes went), or lowered less (a bend, or a crawl). The database's nearest examples decide
// among what is left.
const std::vector<std::string>& AllowedLabels(const std::vector<planner::PathSample>& path,
                                              const PathSegment& segment);

// The heights of a segment as the classifier takes them: 5 x frames.
Eigen::MatrixXd SegmentHeights(const std::vector<planner::PathSample>& path,
                               const PathSegment& segment);
SegmentParams ComputeSegmentParams(const std::vector<planner::PathSample>& path,
                                   const PathSegment& segment, const planner::BoxHeights& neutral);

// Classifies every segment among its allowed labels (see AllowedLabels). An event longer than
// the database's examples (`window_s`, 5/4 of it as for clips) is classified by the window of
// that length around its peak: a crawl under a deep slab is mostly crawling, as are the
// examples cut from the crawl clips, while its way down and up resembles a bend's.
std::vector<ClassifiedSegment> ClassifySegments(const std::vector<planner::PathSample>& path,
                                                const std::vector<PathSegment>& segments,
                                                const motiondb::BehaviourClassifier& classifier,
                                                const planner::BoxHeights& neutral,
                                                const motiondb::HeightVectorParams& vector,
                                                double window_s);

}  // namespace mocapnav::segment
