#include "scenario/scenario.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/failpoint.h"
#include "core/log.h"
#include "mocap/bvh.h"
#include "motiondb/behaviour_classifier.h"
#include "retarget/retargeter.h"
#include "scenario/db_figures.h"
#include "scenario/motion_figures.h"
#include "scenario/motion_output.h"
#include "scenario/pipeline.h"
#include "scenario/plan_outputs.h"
#include "scenario/plan_step.h"
#include "scenario/synthesis_metrics.h"
#include "synthesis/quality_metrics.h"

namespace mocapnav::scenario {
namespace {

// A motion that passes through an obstacle is wrong, whatever else it gets right: its status
// says so and names the frames (the outputs are still written, to see where).
void JudgePenetration(ScenarioResult& r) {
    const nlohmann::json& q = r.synthesis_metrics["quality"];
    const int frames = q.value("penetrating_frames", 0);
    if (frames == 0) return;
    std::vector<std::string> runs;
    for (const auto& run : q["penetrating_frame_runs"]) {
        const int a = run[0], b = run[1];
        runs.push_back(a == b ? std::to_string(a) : fmt::format("{}-{}", a, b));
    }
    r.status = core::ScenarioStatus::kPenetrating;
    r.error = fmt::format(
        "the motion passes through an obstacle: {} frames more than {:g} cm inside one (deepest "
        "{:.3f} m, frame {}): frames {}",
        frames, 100 * synthesis::kPenetrationToleranceM, q.value("penetration_max_m", 0.0),
        q.value("penetration_max_frame", -1), fmt::join(runs, ", "));
}

// A motion that would drop an event or pass through an obstacle is not shown: the status says
// which events did not fit and by how much, and synthesis.json lists them.
bool RefuseConflictingMotion(ScenarioResult& r, const std::filesystem::path& dir) {
    if (r.motion.conflicts.empty()) return false;
    std::vector<std::string> why;
    nlohmann::json list = nlohmann::json::array();
    for (const synthesis::EventConflict& c : r.motion.conflicts) {
        why.push_back(c.ToString());
        list.push_back({{"before", c.before_label},
                        {"before_segment", c.before},
                        {"after", c.after_label},
                        {"after_segment", c.after},
                        {"at_s_m", c.at_s_m},
                        {"missing_m", c.missing_m}});
    }
    r.status = core::ScenarioStatus::kNoMotion;
    r.error = fmt::format("no clip sequence keeps every event clear of the obstacles: {}",
                          fmt::join(why, "; "));
    r.synthesis_metrics = {
        {"status", core::ScenarioStatusName(r.status)}, {"reason", r.error}, {"conflicts", list}};
    core::WriteFileAtomic(dir / "synthesis.json", r.synthesis_metrics.dump(2) + "\n");
    return true;
}

// What the renderer draws: the motion, each frame's and path sample's behaviour, the boxes
// and the roadmap's edges.
RenderInputs RenderInputsFor(const ScenarioResult& r, mocap::Clip motion,
                             const planner::BoxModelParams& box, const planner::Roadmap* map) {
    RenderInputs in;
    in.motion = std::move(motion);
    in.frame_labels.assign(r.motion.frames.size(), "walk");
    for (const auto& seg : r.motion.segments) {
        for (int f = seg.first_frame;
             f <= seg.last_frame && f < static_cast<int>(r.motion.frames.size()); ++f)
            in.frame_labels[static_cast<size_t>(f)] = seg.label;
    }
    in.path = r.plan.samples;
    in.path_labels.assign(in.path.size(), "walk");
    for (const auto& seg : r.segments) {
        for (int i = seg.range.first; i <= seg.range.last && i < static_cast<int>(in.path.size());
             ++i)
            in.path_labels[static_cast<size_t>(i)] = seg.label;
    }
    in.boxes = box.boxes;
    if (!map) return in;
    for (const auto& e : map->edges) {
        in.roadmap.push_back({map->milestones[static_cast<size_t>(e.a)].position.cast<float>(),
                              map->milestones[static_cast<size_t>(e.b)].position.cast<float>()});
    }
    return in;
}

// The failpoint stage names (core/failpoint.h) of the steps that start a stage.
const char* FailpointStage(core::Stage st) {
    switch (st) {
        case core::Stage::kRoadmap:
            return "plan";
        case core::Stage::kSegmentation:
            return "segment";
        case core::Stage::kSynthesis:
            return "synthesize";
        case core::Stage::kRender:
            return "render";
        default:
            return nullptr;
    }
}

// 4. The motion library of the character's clip, from every clip and the database. The crawl
// chain's clips come from other subjects and skeletons: retargeted onto the character (in
// place), they drive it as its own clips do.
void BuildLibrary(SharedResources& shared, std::vector<mocap::LibraryClip> clips) {
    const auto character =
        std::find_if(clips.begin(), clips.end(), [&](const mocap::LibraryClip& c) {
            return c.collection == "cmu" && c.clip.name == shared.character.clip;
        });
    if (character == clips.end())
        throw core::InputError(
            fmt::format("the character clip {} is not in the data", shared.character.clip));
    const anim::CharacterRig rig = anim::MakeRig(character->clip, character->path.string());
    const retarget::HumanoidSkeleton target =
        retarget::SkeletonOfClip(character->clip, character->path.string());
    // The crawl on hands and knees when the extra clips are in (the SFU one), beside the prone.
    std::optional<synthesis::CrawlChainClips> on_hands;
    const synthesis::CrawlChainClips hands_and_knees = synthesis::CrawlChainClips::HandsAndKnees();
    if (std::any_of(clips.begin(), clips.end(), [&](const mocap::LibraryClip& c) {
            return c.collection == "extra" && c.clip.name == hands_and_knees.crawl;
        }))
        on_hands = hands_and_knees;
    std::vector<std::string> chain;
    for (const auto& names : {synthesis::CrawlChainClips{}.Names(), hands_and_knees.Names()})
        chain.insert(chain.end(), names.begin(), names.end());
    for (mocap::LibraryClip& c : clips) {
        if (std::find(chain.begin(), chain.end(), c.clip.name) == chain.end() ||
            anim::CanDrive(rig, *c.clip.skeleton, nullptr))
            continue;
        const std::string name = c.clip.name;
        c.clip = retarget::Retargeter(retarget::SkeletonOfClip(c.clip, c.path.string()), target)
                     .Retarget(c.clip);
        c.clip.name = name;
    }
    shared.library = std::make_unique<synthesis::MotionLibrary>(
        synthesis::BuildMotionLibrary(character->clip, character->path.string(), clips, shared.db,
                                      synthesis::DefaultLocomotionClips(), {}, on_hands));
}

}  // namespace

std::vector<std::string> ScenarioResult::labels() const {
    std::vector<std::string> out;
    for (const auto& s : segments) out.push_back(s.label);
    return out;
}

std::unique_ptr<SharedResources> BuildSharedResources(const DataOptions& data,
                                                      const motiondb::DatabaseConfig& config) {
    auto shared = std::make_unique<SharedResources>();
    shared->data_description = data.Describe();
    std::vector<mocap::LibraryClip> clips;
    {
        core::ScopedStageTimer t(&shared->build_times, core::Stage::kParse);
        clips = data.Load();
    }
    std::vector<motiondb::SourceClip> sources;
    {
        core::ScopedStageTimer t(&shared->build_times, core::Stage::kForwardKinematics);
        sources = motiondb::PrepareSourceClips(clips, config);
    }
    std::vector<motiondb::MotionExample> examples;
    {
        core::ScopedStageTimer t(&shared->build_times, core::Stage::kHeightVectors);
        examples = motiondb::MakeExamples(sources, config);
    }
    {
        core::ScopedStageTimer t(&shared->build_times, core::Stage::kPca);
        shared->db =
            motiondb::MotionDatabase::Build(std::move(examples), config, shared->data_description);
    }
    shared->character = LoadCharacter(data);
    BuildLibrary(*shared, std::move(clips));
    return shared;
}

void SaveSharedResources(const SharedResources& shared, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    shared.db.Save(dir / "motiondb.bin");
    const Character& c = shared.character;
    nlohmann::json times = nlohmann::json::object();
    for (int s = 0; s < core::kStageCount; ++s) {
        const auto stage = static_cast<core::Stage>(s);
        if (shared.build_times.Calls(stage) > 0)
            times[std::string(core::StageName(stage))] = shared.build_times.Seconds(stage);
    }
    const nlohmann::json j = {
        {"data", shared.data_description}, {"clip", c.clip},       {"source", c.source},
        {"stature_m", c.stature_m},        {"neutral", c.neutral}, {"build_times_s", times}};
    core::WriteFileAtomic(dir / "character.json", j.dump(2) + "\n");
}

std::unique_ptr<SharedResources> LoadSharedResources(const std::filesystem::path& dir,
                                                     const DataOptions& data) {
    auto shared = std::make_unique<SharedResources>();
    shared->db = motiondb::MotionDatabase::Load(dir / "motiondb.bin");
    const std::filesystem::path file = dir / "character.json";
    try {
        const auto j = nlohmann::json::parse(core::ReadFile(file));
        shared->data_description = j.at("data").get<std::string>();
        Character& c = shared->character;
        c.clip = j.at("clip").get<std::string>();
        c.source = j.at("source").get<std::string>();
        c.stature_m = j.at("stature_m").get<double>();
        c.neutral = j.at("neutral").get<planner::BoxHeights>();
        c.box_model = planner::BoxModelParams::FromPointHeights(c.neutral, c.stature_m);
        for (const auto& [name, seconds] : j.at("build_times_s").items()) {
            for (int s = 0; s < core::kStageCount; ++s)
                if (core::StageName(static_cast<core::Stage>(s)) == name)
                    shared->build_times.Add(static_cast<core::Stage>(s), seconds.get<double>());
        }
    } catch (const nlohmann::json::exception& e) {
        throw core::InputError({file.string()}, fmt::format("not a character file: {}", e.what()));
    }
    BuildLibrary(*shared, data.Load());
    return shared;
}

namespace {

// The steps of one scenario, each writing its outputs into `dir` and its times into the
// result. Figures are written as scripts (unless settings.figures is kNone): RunScenario
// draws them.
class ScenarioSteps {
  public:
    ScenarioSteps(const SharedResources& shared, const scene::Scene& scene,
                  const ScenarioSettings& settings, const std::filesystem::path& dir)
        : shared_(shared),
          scene_(scene),
          settings_(settings),
          dir_(dir),
          figures_(settings.figures == report::FigureMode::kNone ? report::FigureMode::kNone
                                                                 : report::FigureMode::kScript),
          ps_(PlannerSettingsFor(scene, settings)),
          box_(shared.character.box_model) {}

    ScenarioResult Run() {
        Stage(core::Stage::kRoadmap);
        if (!Plan()) return std::move(r_);
        Stage(core::Stage::kSegmentation);
        SegmentAndClassify();
        Stage(core::Stage::kSynthesis);
        std::optional<mocap::Clip> written = Synthesize();
        if (!written || !settings_.render) return std::move(r_);
        Stage(core::Stage::kRender);
        Render(std::move(*written));
        return std::move(r_);
    }

  private:
    void Stage(core::Stage st) const {
        core::ThrowIfInterrupted();
        if (settings_.on_stage) settings_.on_stage(st);
        if (const char* name = FailpointStage(st)) core::Failpoint(name);
    }

    // 1. Plan; false when there is no path (the status says why).
    bool Plan() {
        PlanOrFollow();
        r_.plan = std::move(step_.plan);
        if (step_.planner)
            r_.times.Add(core::Stage::kRoadmap,
                         r_.plan.roadmap_loaded ? 0.0 : r_.plan.learning.seconds);
        r_.times.Add(core::Stage::kQuery, r_.plan.query.seconds);
        r_.times.Add(core::Stage::kSmoothing, r_.plan.smoothing.seconds);
        WritePlanOutputs(dir_, r_.plan, scene_, ps_, shared_.character, Roadmap(), figures_);
        if (r_.plan.solved()) return true;
        r_.status = planner::ScenarioStatusOf(r_.plan.status);
        r_.error = r_.plan.reason;
        return false;
    }

    // The scene planned here, or the crowd's plan followed.
    void PlanOrFollow() {
        if (settings_.plan) {
            step_.plan = *settings_.plan;
            return;
        }
        if (!scene_.characters.empty())
            throw core::InputError({scene_.file.string()},
                                   "a scene of many characters: `mocapnav run` plans them together "
                                   "(batches of such scenes are not supported yet)");
        // OMPL's planners report no learning time of their own: their whole run is timed.
        core::ScopedStageTimer t(planner::IsOmplBaseline(ps_.kind) ? &r_.times : nullptr,
                                 core::Stage::kRoadmap);
        PlanScene(scene_, box_, ps_, settings_.roadmap, step_);
    }

    // 2. Segment and classify.
    void SegmentAndClassify() {
        const planner::BoxHeights neutral = box_.Neutral();
        std::vector<segment::PathSegment> pieces;
        {
            core::ScopedStageTimer t(&r_.times, core::Stage::kSegmentation);
            pieces =
                segment::SegmentPath(r_.plan.samples, neutral, ps_.fps, settings_.segmentation);
        }
        {
            core::ScopedStageTimer t(&r_.times, core::Stage::kClassification);
            const motiondb::BehaviourClassifier classifier(shared_.db);
            r_.segments = segment::ClassifySegments(r_.plan.samples, pieces, classifier, neutral,
                                                    shared_.db.config().vector,
                                                    shared_.db.config().cutting.window_s);
        }
        DrawSegmentsFigure(shared_.db, r_.segments,
                           fmt::format("{}: {} segments classified among the database", scene_.name,
                                       r_.segments.size()),
                           dir_ / "fig_segments_pca.png", figures_);
    }

    // 3. Synthesize, audit and write the motion; none when it is refused.
    std::optional<mocap::Clip> Synthesize() {
        {
            core::ScopedStageTimer t(&r_.times, core::Stage::kSynthesis);
            synthesis::SynthesisParams params = settings_.synthesis;
            params.scene = &scene_;
            r_.motion =
                synthesis::Synthesize(*shared_.library, r_.plan.samples, r_.segments, box_, params);
        }
        if (RefuseConflictingMotion(r_, dir_)) return std::nullopt;
        {
            core::ScopedStageTimer t(&r_.times, core::Stage::kAudit);
            r_.synthesis_metrics = SynthesisMetrics(shared_, r_, scene_, settings_);
        }
        JudgePenetration(r_);
        DrawContactFigure(
            shared_.library->rig, r_.motion,
            fmt::format("{}: feet and hands, contacts marked below zero", scene_.name),
            dir_ / "fig_contacts.png", figures_);
        mocap::Clip character_motion =
            mocap::ClipFromDocument(synthesis::ToBvh(*shared_.library, r_.motion), "motion",
                                    shared_.library->rig.unit_to_m);
        nlohmann::json retarget;
        mocap::Clip written =
            WriteMotion(std::move(character_motion), settings_.skeleton,
                        synthesis::MotionJson(r_.motion, r_.segments), dir_, &retarget);
        if (!settings_.skeleton.empty()) r_.synthesis_metrics["retarget"] = retarget;
        core::WriteFileAtomic(dir_ / "synthesis.json", r_.synthesis_metrics.dump(2) + "\n");
        return written;
    }

    // 4. Render.
    void Render(mocap::Clip written) {
        const RenderInputs in = RenderInputsFor(r_, std::move(written), box_, Roadmap());
        r_.render =
            RenderScenario(scene_, in, settings_.render_options, dir_, settings_.render_progress);
        r_.times.Add(core::Stage::kBvhBuild, r_.render->static_build_s + r_.render->update_s);
        r_.times.Add(core::Stage::kRender, r_.render->render_s);
        r_.times.Add(core::Stage::kEncode, r_.render->encode_s + r_.render->write_s);
    }

    const planner::Roadmap* Roadmap() const {
        return step_.planner ? step_.planner->roadmap_or_null() : nullptr;
    }

    const SharedResources& shared_;
    const scene::Scene& scene_;
    const ScenarioSettings& settings_;
    const std::filesystem::path& dir_;
    const report::FigureMode figures_;
    const planner::PlannerSettings ps_;
    const planner::BoxModelParams& box_;
    PlanStep step_;
    ScenarioResult r_;
};

// Plan, segment and classify, synthesize, render: RunScenario but for drawing the figures.
ScenarioResult RunStages(const SharedResources& shared, const scene::Scene& scene,
                         const ScenarioSettings& settings, const std::filesystem::path& dir) {
    return ScenarioSteps(shared, scene, settings, dir).Run();
}

}  // namespace

ScenarioResult RunScenario(const SharedResources& shared, const scene::Scene& scene,
                           const ScenarioSettings& settings, const std::filesystem::path& dir) {
    ScenarioResult r = RunStages(shared, scene, settings, dir);
    if (settings.figures == report::FigureMode::kDraw)
        report::DrawFigures(report::UndrawnFigures(dir));
    return r;
}

}  // namespace mocapnav::scenario
