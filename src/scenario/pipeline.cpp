#include "scenario/pipeline.h"

#include "core/error.h"
#include "core/log.h"

namespace mocapnav::scenario {

motiondb::DatabaseConfig LoadDatabaseConfig(const std::string& yaml) {
    return yaml.empty() ? motiondb::DatabaseConfig{} : motiondb::DatabaseConfig::FromYaml(yaml);
}

std::vector<motiondb::MotionExample> BuildExamples(const DataOptions& data,
                                                   const motiondb::DatabaseConfig& config,
                                                   core::StageTimes* times) {
    std::vector<mocap::LibraryClip> clips;
    {
        core::ScopedStageTimer t(times, core::Stage::kParse);
        clips = data.Load(config.labels);
    }
    std::vector<motiondb::SourceClip> sources;
    {
        core::ScopedStageTimer t(times, core::Stage::kForwardKinematics);
        sources = motiondb::PrepareSourceClips(clips, config);
    }
    core::ScopedStageTimer t(times, core::Stage::kHeightVectors);
    return motiondb::MakeExamples(sources, config);
}

motiondb::MotionDatabase BuildDatabase(const DataOptions& data,
                                       const motiondb::DatabaseConfig& config,
                                       core::StageTimes* times) {
    std::vector<motiondb::MotionExample> examples = BuildExamples(data, config, times);
    core::ScopedStageTimer t(times, core::Stage::kPca);
    return motiondb::MotionDatabase::Build(std::move(examples), config, data.Describe());
}

planner::PlannerSettings PlannerSettingsFor(const scene::Scene& scene) {
    planner::PlannerSettings s;
    s.seed = scene.seed;
    if (scene.planner.milestones) s.milestones = *scene.planner.milestones;
    if (scene.planner.neighbours) s.neighbours = *scene.planner.neighbours;
    if (scene.planner.walk_speed_mps) s.walk_speed_mps = *scene.planner.walk_speed_mps;
    if (scene.planner.resolution_m) s.resolution_m = *scene.planner.resolution_m;
    if (scene.planner.plain_sight) s.plain_sight = *scene.planner.plain_sight;
    if (scene.render.fps) s.fps = *scene.render.fps;
    return s;
}

Character ResolveCharacter(const DataOptions& data) {
    try {
        return LoadCharacter(data);
    } catch (const core::InputError& e) {
        core::Log().warn("{}; sizing the box model from a 1.57 m stature instead", e.what());
        return CharacterFromStature(1.57);
    }
}

}  // namespace mocapnav::scenario
