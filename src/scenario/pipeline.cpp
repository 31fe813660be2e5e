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

Character ResolveCharacter(const DataOptions& data) {
    try {
        return LoadCharacter(data);
    } catch (const core::InputError& e) {
        core::Log().warn("{}; sizing the box model from a 1.57 m stature instead", e.what());
        return CharacterFromStature(1.57);
    }
}

}  // namespace mocapnav::scenario
