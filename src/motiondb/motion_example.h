#pragma once
// Labelled examples of the motion database. Long clips hold several behaviours or repeat one,
// so a clip is cut into examples by a documented rule (CuttingRule): windows of fixed length
// around each event (a jump's flight, a bend's lowest point) in jump and bend clips, and
// consecutive windows of the same length in walk and run clips.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "motiondb/behaviour.h"
#include "motiondb/clip_analysis.h"

namespace mocapnav::motiondb {

struct CuttingRule {
    double window_s = 2.0;           // duration of every example (about two gait cycles)
    double locomotion_step_s = 0.5;  // walk/run windows start this far apart (overlapping)
    int max_locomotion_windows = 3;  // per walk/run clip, so long walks do not swamp the rest
    double jump_feet_rise_m = 0.15;  // jump event: the feet midpoint this far above its clip median
    double bend_head_drop_m = 0.30;  // bend event: the head this far below its clip median ...
    double bend_feet_max_m = 0.20;   // ... while the feet midpoint stays this low
    double min_event_gap_s = 1.0;    // events closer than this are one event
};

// Walk and run: one behaviour, the gait (see behaviour.h).
inline bool IsGait(const std::string& label) { return IsGait(BehaviourOf(label)); }

// A window of frames [first, last] (inclusive) of one clip; `peak` is the event frame, or -1.
struct ExampleWindow {
    int first = 0;
    int last = 0;
    int peak = -1;
};

// Where the events of a clip are, by its label: "jump" and "bend" clips give one window per
// event; "walk", "run" and "crawl" clips give consecutive windows (a crawl's only where the
// pelvis is off the floor, not lying); other labels give none. A jump or
// bend clip whose events fall under the thresholds gives one window around its largest
// excursion instead.
std::vector<ExampleWindow> CutClip(const Eigen::MatrixXd& heights, double fps,
                                   const std::string& label, const CuttingRule& rule);

// The window a query clip is classified by: the rule's window length around the clip's
// largest excursion (the whole clip when it is not longer than 1.25 windows).
ExampleWindow QueryWindow(const Eigen::MatrixXd& heights, double fps, const CuttingRule& rule);

// The parameters the synthesis controllers select examples by.
struct ExampleParams {
    double speed_mps = 0;             // mean ground speed of the smoothed pelvis
    double turn_rate_dps = 0;         // hip-line heading change per second, left positive
    double jump_height_pelvis_m = 0;  // peak rise of the pelvis above its clip median
    double jump_height_feet_m = 0;    // peak rise of the feet midpoint above its clip median
    double bend_depth_m = 0;          // drop of the highest point (head) below its clip median
    double duration_s = 0;
};

ExampleParams ComputeExampleParams(const ClipAnalysis& analysis, const ExampleWindow& window,
                                   double fps);

struct MotionExample {
    std::string label;
    std::string clip;        // source clip name, e.g. "02_06"
    std::string collection;  // "cmu" or "extra"
    ExampleWindow window;    // frames of the clip (after its skipped frames)
    double fps = 120;
    ExampleParams params;
    Eigen::VectorXd height_vector;  // 5m values
    std::string ToString() const;
};

}  // namespace mocapnav::motiondb
