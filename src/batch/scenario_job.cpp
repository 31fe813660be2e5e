#include "batch/scenario_job.h"

#include <algorithm>

#include <fmt/format.h>

namespace mocapnav::batch {
namespace {

std::string Quote(const std::string& s) {
    return s.find_first_of(" \"'$") == std::string::npos ? s : "'" + s + "'";
}

// The options every command for this batch repeats: data, database, rendering.
std::vector<std::string> CommonArgs(const BatchOptions& o) {
    std::vector<std::string> a;
    if (!o.render) a.push_back("--no-render");
    if (!o.data.mocap.empty()) a.insert(a.end(), {"--mocap", o.data.mocap});
    if (!o.data.data.empty()) a.insert(a.end(), {"--data", o.data.data});
    if (!o.data.accad.empty()) a.insert(a.end(), {"--accad", o.data.accad});
    if (o.data.with_extra) a.push_back("--with-extra");
    if (!o.data.extra.empty()) a.insert(a.end(), {"--extra", o.data.extra});
    if (!o.config.empty()) a.insert(a.end(), {"--config", o.config});
    if (!o.embree_isa.empty()) a.insert(a.end(), {"--embree-isa", o.embree_isa});
    if (!o.render_mode.empty()) a.insert(a.end(), {"--render-mode", o.render_mode});
    if (!o.skeleton.empty()) a.insert(a.end(), {"--skeleton", o.skeleton.string()});
    if (o.figures != "auto") a.insert(a.end(), {"--figures", o.figures});
    return a;
}

}  // namespace

std::string ReproCommand(const BatchSpec& b, const ScenarioSpec& s, const BatchOptions& o) {
    std::string cmd = fmt::format("mocapnav batch {} -o {} --only {}", Quote(b.file.string()),
                                  Quote(o.output.string()), s.name);
    for (const std::string& a : CommonArgs(o)) {
        cmd += ' ';
        cmd += Quote(a);
    }
    return cmd;
}

scenario::ScenarioContext ContextFor(const BatchSpec& batch, const ScenarioSpec& spec,
                                     const BatchOptions& o, const std::string& fingerprint,
                                     int jobs) {
    scenario::ScenarioContext ctx;
    ctx.name = spec.name;
    ctx.batch = batch.name;
    ctx.index = static_cast<int>(std::find_if(batch.scenarios.begin(), batch.scenarios.end(),
                                              [&](const auto& b) { return b.name == spec.name; }) -
                                 batch.scenarios.begin());
    ctx.scene_file = spec.scene_file.string();
    ctx.repro = ReproCommand(batch, spec, o);
    ctx.fingerprint = fingerprint;
    ctx.jobs = jobs;
    return ctx;
}

std::vector<std::string> WorkerArgv(const BatchSpec& batch, const BatchOptions& o,
                                    const WorkerOptions& w) {
    std::vector<std::string> argv = {
        o.executable.string(), "batch-worker", batch.file.string(), "-o",
        o.output.string(),     "--shared",     w.shared.string(),   "--jobs",
        std::to_string(w.jobs)};
    for (const std::string& a : CommonArgs(o)) argv.push_back(a);
    return argv;
}

std::string WorkerJobLine(const std::string& scenario, const std::string& fingerprint,
                          int threads) {
    return fmt::format("run {} {} {}", scenario, fingerprint, threads);
}

}  // namespace mocapnav::batch
