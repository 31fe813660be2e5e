#pragma once
// The batch runner: the database and character built once and shared read-only, then the
// scenarios run in parallel (at most `jobs` at once, all inside one TBB arena so rendering
// inside them never oversubscribes the machine). A scenario that fails is recorded with its
// error and the command that reproduces it and spoils no other; one whose inputs, settings
// and binary are unchanged since its last good run is skipped.

#include <filesystem>
#include <string>
#include <vector>

#include "batch/batch_file.h"
#include "batch/data_source.h"

namespace mocapnav::batch {

struct BatchOptions {
    std::filesystem::path output = "renders";
    int jobs = 0;  // scenarios at once; 0: one per hardware thread, at most the count
    std::vector<std::string> only;  // run only these scenario names
    int shard_index = 1, shard_count = 1;
    bool render = true;
    bool force = false;  // rerun even what is up to date
    DataOptions data;
    std::string config;        // database config YAML ("" for the paper's)
    bool interactive = false;  // draw progress on the terminal
};

struct ScenarioOutcome {
    std::string name, status, error, repro;
    bool skipped = false;  // up to date: not rerun
    double wall_s = 0;
    std::filesystem::path dir;
};

struct BatchResult {
    std::vector<ScenarioOutcome> outcomes;
    double wall_s = 0, shared_build_s = 0;
    int jobs = 1;
    int Failed() const;
};

BatchResult RunBatch(const BatchSpec& batch, const BatchOptions& options);

// The fingerprint that decides whether a scenario is up to date: its scene file and the
// mesh files it names, its settings, the database config, the data's manifests and the
// mocapnav binary itself.
std::string ScenarioFingerprint(const ScenarioSpec& spec, const BatchOptions& options);

}  // namespace mocapnav::batch
