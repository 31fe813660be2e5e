#pragma once
// One scenario end to end (Recast-style numbered steps): plan, segment and classify,
// synthesize, (render), with every output written into the scenario's folder. The resources
// every scenario shares (database, character, motion library) are built once.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/stage.h"
#include "motiondb/motion_database.h"
#include "planner/planner.h"
#include "report/figure.h"
#include "scenario/character.h"
#include "scenario/data_source.h"
#include "scenario/render_scenario.h"
#include "scene/scene.h"
#include "segment/path_segmenter.h"
#include "synthesis/motion_synthesizer.h"

namespace mocapnav::scenario {

// Built once, then shared read-only by every scenario (and thread).
struct SharedResources {
    std::string data_description;
    motiondb::MotionDatabase db;
    Character character;
    std::unique_ptr<synthesis::MotionLibrary> library;
    core::StageTimes build_times;  // parse, fk, height vectors, pca
};

// 1. load clips, 2. database, 3. character, 4. motion library.
std::unique_ptr<SharedResources> BuildSharedResources(const DataOptions& data,
                                                      const motiondb::DatabaseConfig& config);

// Hands the database and the character to other processes: `dir`/motiondb.bin and
// `dir`/character.json, each written atomically.
void SaveSharedResources(const SharedResources& shared, const std::filesystem::path& dir);
// Reads what SaveSharedResources wrote and rebuilds the motion library from the clips of
// `data` (which must be the data the database was built from).
std::unique_ptr<SharedResources> LoadSharedResources(const std::filesystem::path& dir,
                                                     const DataOptions& data);

struct ScenarioSettings {
    planner::PlannerKind planner = planner::PlannerKind::kChainmailPrm;
    long seed = -1;               // < 0: the scene's
    double max_planning_s = -1;   // < 0: the planner's default budget; 0: none
    double max_planning_mb = -1;  // likewise
    segment::SegmentationParams segmentation;
    synthesis::SynthesisParams synthesis;
    std::string roadmap;  // load it when it exists, else save the learned one there
    // A plan made already (a crowd's character, planned with the others): followed as it is.
    const planner::PlanResult* plan = nullptr;
    std::filesystem::path skeleton;  // motion.bvh retargeted onto this BVH's skeleton ("" : none)
    bool render = true;
    // kDraw: the figures' PNGs at the end of the run, all in one gnuplot process; kScript:
    // their data and scripts only (report::DrawFigures draws them later); kNone: none.
    report::FigureMode figures = report::FigureMode::kDraw;
    RenderOptions render_options;
    render::ProgressFn render_progress;
    std::function<void(core::Stage)> on_stage;  // told as each step starts (progress displays)
};

struct ScenarioResult {
    core::ScenarioStatus status = core::ScenarioStatus::kOk;
    std::string error;
    core::StageTimes times;
    planner::PlanResult plan;
    std::vector<segment::ClassifiedSegment> segments;
    synthesis::SynthesisResult motion;
    nlohmann::json synthesis_metrics;
    std::optional<render::SequenceReport> render;
    std::vector<std::string> labels() const;
};

// Runs plan -> segment -> classify -> synthesize -> render and writes path.csv, plan.json,
// roadmap.vtp, path.vtp, the planner figures, motion.bvh, motion.json, synthesis.json,
// frames/, video.mp4 and strobe.png into `dir`.
// Planning failure is a status (and leaves the planner's outputs); bad input throws.
ScenarioResult RunScenario(const SharedResources& shared, const scene::Scene& scene,
                           const ScenarioSettings& settings, const std::filesystem::path& dir);

}  // namespace mocapnav::scenario
