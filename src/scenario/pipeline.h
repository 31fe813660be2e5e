#pragma once
// The composing functions of mocapnav (Recast-style numbered steps); the only place that
// knows every stage.

#include <string>
#include <vector>

#include "core/stage.h"
#include "motiondb/database_config.h"
#include "motiondb/motion_database.h"
#include "planner/planner_settings.h"
#include "scenario/character.h"
#include "scenario/data_source.h"
#include "scene/scene.h"

namespace mocapnav::scenario {

// The database config: a YAML file when given, the paper's defaults otherwise.
motiondb::DatabaseConfig LoadDatabaseConfig(const std::string& yaml);

// 1. load clips (parse), 2. analyse them (FK + heights), 3. cut examples, 4. kernel PCA.
motiondb::MotionDatabase BuildDatabase(const DataOptions& data,
                                       const motiondb::DatabaseConfig& config,
                                       core::StageTimes* times);
// Steps 1-3 only.
std::vector<motiondb::MotionExample> BuildExamples(const DataOptions& data,
                                                   const motiondb::DatabaseConfig& config,
                                                   core::StageTimes* times);

// The character measured from the data, or, without data, the CMU proportions at 1.57 m
// (with a warning saying so).
Character ResolveCharacter(const DataOptions& data);

}  // namespace mocapnav::scenario
