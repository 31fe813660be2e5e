#include "batch/batch_runner.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

#include <fmt/format.h>
#include <tbb/task_arena.h>

#include "batch/ompl_log.h"
#include "batch/pipeline.h"
#include "batch/progress.h"
#include "batch/scenario.h"
#include "batch/scenario_metrics.h"
#include "core/atomic_file.h"
#include "core/build_info.h"
#include "core/error.h"
#include "core/rng.h"

namespace mocapnav::batch {
namespace {

namespace fs = std::filesystem;

std::string Quote(const std::string& s) {
    return s.find_first_of(" \"'$") == std::string::npos ? s : "'" + s + "'";
}

std::string ReproCommand(const BatchSpec& b, const ScenarioSpec& s, const BatchOptions& o) {
    std::string cmd = fmt::format("mocapnav batch {} -o {} --only {}", Quote(b.file.string()),
                                  Quote(o.output.string()), s.name);
    if (!o.render) cmd += " --no-render";
    if (!o.data.mocap.empty()) cmd += " --mocap " + Quote(o.data.mocap);
    if (o.data.with_extra) cmd += " --with-extra";
    if (!o.config.empty()) cmd += " --config " + Quote(o.config);
    return cmd;
}

std::string RenderKey(const RenderOptions& r) {
    return fmt::format(
        "camera={} size={}x{} spp={} frames={}:{} write={} video={} format={} "
        "strobe={} roadmap={} boxes={} color={} seed={} sun={}",
        r.camera.value_or("-"), r.size ? (*r.size)[0] : 0, r.size ? (*r.size)[1] : 0,
        r.spp.value_or(0), r.first, r.last, r.frames, r.video, r.format, r.strobe, r.roadmap,
        r.boxes, r.color, r.seed ? static_cast<long>(*r.seed) : -1L, r.sun_angle_deg);
}

// True when a previous run left a good metrics.json with this fingerprint and its outputs.
bool UpToDate(const fs::path& dir, const std::string& fingerprint) {
    const fs::path metrics = dir / "metrics.json";
    if (!fs::exists(metrics)) return false;
    try {
        const auto j = nlohmann::json::parse(core::ReadFile(metrics));
        if (j.value("status", "") != "ok" || j.value("inputs_fingerprint", "") != fingerprint)
            return false;
        for (const auto& [key, file] : j.at("outputs").items()) {
            if (!fs::exists(dir / file.get<std::string>())) return false;
        }
        return true;
    } catch (const std::exception&) {
        return false;  // unreadable: redo it
    }
}

}  // namespace

int BatchResult::Failed() const {
    return static_cast<int>(std::count_if(outcomes.begin(), outcomes.end(),
                                          [](const auto& o) { return o.status != "ok"; }));
}

std::string ScenarioFingerprint(const ScenarioSpec& spec, const BatchOptions& o) {
    std::uint64_t h = core::HashString(kMetricsFormat);
    auto add = [&](std::string_view s) { h = core::HashCombine(h, core::HashString(s)); };
    auto add_file = [&](const fs::path& p) {
        add(p.filename().string());
        add(fs::exists(p) ? core::ReadFile(p) : std::string("<missing>"));
    };
    add_file(spec.scene_file);
    try {
        for (const auto& obstacle : scene::LoadScene(spec.scene_file).obstacles) {
            if (!obstacle.file.empty()) add_file(obstacle.file);
        }
    } catch (const core::InputError&) {
        add("<unreadable scene>");  // the run will fail and say why
    }
    add(fmt::format("name={} seed={} render={} {}", spec.name, spec.seed.value_or(-1), o.render,
                    RenderKey(spec.render)));
    add(o.config.empty() ? std::string("<paper database>") : core::ReadFile(o.config));
    try {
        for (const auto& [name, dir] : o.data.Folders()) add_file(dir / "MANIFEST.tsv");
    } catch (const core::InputError&) {
        add("<no data>");
    }
    add(core::ExecutableFingerprint());
    return fmt::format("{:016x}", h);
}

BatchResult RunBatch(const BatchSpec& batch, const BatchOptions& o) {
    const core::Stopwatch wall;
    std::vector<ScenarioSpec> chosen = Shard(batch.scenarios, o.shard_index, o.shard_count);
    if (!o.only.empty()) {
        for (const std::string& name : o.only) {
            const bool known = std::any_of(batch.scenarios.begin(), batch.scenarios.end(),
                                           [&](const auto& s) { return s.name == name; });
            if (!known) {
                std::string names;
                for (const auto& s : batch.scenarios) names += (names.empty() ? "" : ", ") + s.name;
                throw core::InputError(
                    {batch.file.string()},
                    fmt::format("--only {}: no such scenario (it has {})", name, names));
            }
        }
        std::erase_if(chosen, [&](const ScenarioSpec& s) {
            return std::find(o.only.begin(), o.only.end(), s.name) == o.only.end();
        });
    }
    BatchResult result;
    fs::create_directories(o.output);  // even for an empty shard, so a merge finds it
    const int n = static_cast<int>(chosen.size());
    result.jobs = std::clamp(o.jobs > 0 ? o.jobs : core::HardwareThreads(), 1, std::max(1, n));
    result.outcomes.resize(static_cast<size_t>(n));
    std::vector<std::string> fingerprints(static_cast<size_t>(n));
    std::vector<int> todo;
    for (int i = 0; i < n; ++i) {
        const ScenarioSpec& s = chosen[static_cast<size_t>(i)];
        ScenarioOutcome& out = result.outcomes[static_cast<size_t>(i)];
        out.name = s.name;
        out.dir = o.output / s.name;
        out.repro = ReproCommand(batch, s, o);
        fingerprints[static_cast<size_t>(i)] = ScenarioFingerprint(s, o);
        if (!o.force && UpToDate(out.dir, fingerprints[static_cast<size_t>(i)])) {
            out.status = "ok";
            out.skipped = true;
        } else {
            todo.push_back(i);
        }
    }
    if (todo.empty()) {
        result.wall_s = wall.Elapsed();
        return result;  // nothing changed: not even the database is built
    }

    std::vector<std::string> names;
    for (const auto& s : chosen) names.push_back(s.name);
    BatchProgress progress(names, o.interactive);
    for (int i = 0; i < n; ++i) {
        if (result.outcomes[static_cast<size_t>(i)].skipped) progress.Finished(i, "up to date", 0);
    }
    // The database, character and motion library: once, shared read-only by every scenario.
    const core::Stopwatch shared_watch;
    const std::unique_ptr<SharedResources> shared =
        BuildSharedResources(o.data, LoadDatabaseConfig(o.config));
    result.shared_build_s = shared_watch.Elapsed();

    // Every scenario thread works inside one arena as wide as the machine, so the TBB work
    // of all of them (rendering tiles, loading) shares the cores instead of multiplying.
    // (Measured on 2 cores: scenario threads in TBB's implicit arenas instead, whose workers
    // roam between them, made the paper batch with --jobs 2 about 4% slower.)
    tbb::task_arena arena(core::HardwareThreads());
    std::atomic<size_t> next{0};
    std::exception_ptr interrupted;
    std::mutex mutex;
    auto run_one = [&](int i) {
        const ScenarioSpec& spec = chosen[static_cast<size_t>(i)];
        ScenarioOutcome& out = result.outcomes[static_cast<size_t>(i)];
        const core::Stopwatch watch;
        progress.Started(i);
        ScenarioContext ctx;
        ctx.name = spec.name;
        ctx.batch = batch.name;
        ctx.index =
            static_cast<int>(std::find_if(batch.scenarios.begin(), batch.scenarios.end(),
                                          [&](const auto& b) { return b.name == spec.name; }) -
                             batch.scenarios.begin());
        ctx.scene_file = spec.scene_file.string();
        ctx.repro = out.repro;
        ctx.fingerprint = fingerprints[static_cast<size_t>(i)];
        ctx.data = shared->data_description;
        ctx.jobs = result.jobs;
        ctx.shared_build = &shared->build_times;
        // The stamp goes first and comes back last: an interrupted scenario is never taken
        // for done. Old frames go too, so a shorter motion leaves no stale ones.
        fs::create_directories(out.dir);
        fs::remove(out.dir / "metrics.json");
        fs::remove_all(out.dir / "frames");
        nlohmann::json metrics;
        try {
            const scene::Scene scene = scene::LoadScene(spec.scene_file);
            ScenarioSettings settings;
            if (spec.seed) settings.seed = *spec.seed;
            ctx.seed = spec.seed.value_or(static_cast<long>(scene.seed));
            if (scene.render.fps) settings.synthesis.fps = *scene.render.fps;
            settings.render = o.render;
            settings.render_options = spec.render;
            settings.on_stage = [&](core::Stage st) { progress.Stage(i, st); };
            settings.render_progress = [&](int done, int total) { progress.Frame(i, done, total); };
            const ScenarioResult r = RunScenario(*shared, scene, settings, out.dir);
            out.status = r.status;
            out.error = r.error;
            ctx.wall_s = watch.Elapsed();
            metrics = ScenarioMetrics(r, scene, ctx);
        } catch (const core::Interrupted&) {
            std::lock_guard<std::mutex> lock(mutex);
            interrupted = std::current_exception();
            out.status = "interrupted";
            progress.Finished(i, "interrupted", watch.Elapsed());
            return;
        } catch (const std::exception& e) {
            // InputError (bad scene), InternalError (a bug caught by a check), anything else:
            // this scenario's failure, recorded; the others go on.
            out.status = "failed";
            out.error = e.what();
            ctx.wall_s = watch.Elapsed();
            metrics = FailedScenarioMetrics(out.error, ctx);
        }
        out.wall_s = watch.Elapsed();
        if (metrics.contains("planning"))
            core::WriteFileAtomic(out.dir / "ompl_benchmark.log", OmplBenchmarkLog(metrics));
        core::WriteFileAtomic(out.dir / "metrics.json", metrics.dump(2) + "\n");
        progress.Finished(i, out.status == "ok" ? "ok" : out.status + ": " + out.error, out.wall_s);
    };
    std::vector<std::thread> workers;
    for (int w = 0; w < std::min<int>(result.jobs, static_cast<int>(todo.size())); ++w) {
        workers.emplace_back([&] {
            arena.execute([&] {
                for (size_t k; (k = next++) < todo.size();) {
                    if (core::InterruptRequested()) return;
                    run_one(todo[k]);
                }
            });
        });
    }
    for (auto& t : workers) t.join();
    if (interrupted || core::InterruptRequested()) throw core::Interrupted();
    result.wall_s = wall.Elapsed();
    return result;
}

}  // namespace mocapnav::batch
