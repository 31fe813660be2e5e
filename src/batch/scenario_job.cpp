#include "batch/scenario_job.h"

#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"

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

// Every field of a scenario spec, each under its name, for both directions of the job line.
template <class Spec, class F>
void ForEachField(Spec& s, F&& f) {
    f("name", s.name);
    f("scene_file", s.scene_file);
    f("seed", s.seed);
    f("skeleton", s.skeleton);
    auto& r = s.render;
    f("camera", r.camera);
    f("size", r.size);
    f("spp", r.spp);
    f("first", r.first);
    f("last", r.last);
    f("frame_step", r.frame_step);
    f("variance", r.variance);
    f("denoise", r.denoise);
    f("frames", r.frames);
    f("video", r.video);
    f("format", r.format);
    f("strobe", r.strobe);
    f("contact_sheets", r.contact_sheets);
    f("overlays", r.overlays);
    f("roadmap", r.roadmap);
    f("boxes", r.boxes);
    f("color", r.color);
    f("body", r.body);
    f("cutaway", r.cutaway);
    f("sun_angle_deg", r.sun_angle_deg);
    f("render_seed", r.seed);
    f("embree_isa", r.embree_isa);
    f("render_mode", r.render_mode);
}

template <class T>
void Put(nlohmann::json& j, const char* key, const T& v) {
    j[key] = v;
}
template <class T>
void Put(nlohmann::json& j, const char* key, const std::optional<T>& v) {
    if (v) j[key] = *v;  // absent: left out
}
void Put(nlohmann::json& j, const char* key, const std::filesystem::path& v) {
    j[key] = v.string();
}

// An absent key keeps the default.
template <class T>
void Get(const nlohmann::json& j, const char* key, T& v) {
    if (j.contains(key)) j.at(key).get_to(v);
}
template <class T>
void Get(const nlohmann::json& j, const char* key, std::optional<T>& v) {
    if (j.contains(key)) v = j.at(key).get<T>();
}
void Get(const nlohmann::json& j, const char* key, std::filesystem::path& v) {
    if (j.contains(key)) v = j.at(key).get<std::string>();
}

nlohmann::json SpecJson(const ScenarioSpec& s) {
    nlohmann::json j = nlohmann::json::object();
    ForEachField(s, [&](const char* key, const auto& v) { Put(j, key, v); });
    return j;
}

}  // namespace

std::string WorkerJobLine(const WorkerJobSpec& job) {
    // Only what differs from a default spec: a generated scene's line is its name and file.
    static const nlohmann::json kDefaults = SpecJson(ScenarioSpec{});
    nlohmann::json spec = SpecJson(job.spec);
    for (const auto& [key, value] : kDefaults.items())
        if (spec.contains(key) && spec[key] == value) spec.erase(key);
    return fmt::format("run {} {} {} {}", job.index, job.fingerprint, job.threads, spec.dump());
}

WorkerJobSpec ParseWorkerJobLine(const std::string& line) {
    std::istringstream in(line);
    std::string verb, json;
    WorkerJobSpec job;
    if (in >> verb >> job.index >> job.fingerprint >> job.threads && verb == "run" &&
        std::getline(in >> std::ws, json)) {
        try {
            const auto spec = nlohmann::json::parse(json);
            if (spec.is_object()) {
                ForEachField(job.spec, [&](const char* key, auto& v) { Get(spec, key, v); });
                return job;
            }
        } catch (const nlohmann::json::exception&) {
            // falls through to the error below
        }
    }
    throw core::InternalError(fmt::format("batch-worker: not a job line: '{}'", line));
}

std::string ReproCommand(const BatchSpec& b, const ScenarioSpec& s, const BatchOptions& o) {
    std::string cmd = fmt::format("mocapnav batch {} -o {} --only {}", Quote(b.file.string()),
                                  Quote(o.output.string()), s.name);
    for (const std::string& a : CommonArgs(o)) {
        cmd += ' ';
        cmd += Quote(a);
    }
    return cmd;
}

scenario::ScenarioContext ContextFor(const BatchSpec& batch, const ScenarioSpec& spec, int index,
                                     const BatchOptions& o, const std::string& fingerprint,
                                     int jobs) {
    scenario::ScenarioContext ctx;
    ctx.name = spec.name;
    ctx.batch = batch.name;
    ctx.index = index;
    ctx.scene_file = spec.scene_file.string();
    ctx.repro = ReproCommand(batch, spec, o);
    ctx.fingerprint = fingerprint;
    ctx.jobs = jobs;
    return ctx;
}

std::vector<std::string> WorkerArgv(const BatchSpec& batch, const BatchOptions& o,
                                    const WorkerOptions& w) {
    std::vector<std::string> argv = {o.executable.string(),
                                     "batch-worker",
                                     batch.file.string(),
                                     "--batch-name",
                                     batch.name,
                                     "-o",
                                     o.output.string(),
                                     "--shared",
                                     w.shared.string(),
                                     "--jobs",
                                     std::to_string(w.jobs)};
    for (const std::string& a : CommonArgs(o)) argv.push_back(a);
    return argv;
}

}  // namespace mocapnav::batch
