#include "harnesses.h"

#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "batch/batch_file.h"
#include "compare/tolerance.h"
#include "core/build_info.h"
#include "core/error.h"
#include "core/rng.h"
#include "mocap/body_parts.h"
#include "mocap/bvh.h"
#include "mocap/clip.h"
#include "mocap/forward_kinematics.h"
#include "mocap/manifest.h"
#include "motiondb/database_config.h"
#include "motiondb/motion_database.h"
#include "planner/roadmap.h"
#include "scene/scene.h"

namespace mocapnav::fuzz {
namespace {

namespace fs = std::filesystem;

// A private folder for the files the readers open, made once per process and removed at its
// exit. Batch inputs find the project's scene files beside them, as scenes/paper.yaml does.
const fs::path& Folder() {
    // A plain buffer, not the path: the exit handler runs after the path's destructor.
    static char made[4096];
    static const fs::path dir = [] {
        const std::string pattern = (fs::temp_directory_path() / "mocapnav-fuzz-XXXXXX").string();
        if (pattern.size() >= sizeof(made)) std::abort();
        pattern.copy(made, pattern.size());
        if (!mkdtemp(made)) std::abort();
        const fs::path d = made;
        std::atexit([] {
            std::error_code ignored;
            fs::remove_all(made, ignored);
        });
        for (const auto& e : fs::directory_iterator(core::SourceDir() / "scenes"))
            if (e.path().extension() == ".yaml")
                fs::copy_file(e.path(), d / e.path().filename(),
                              fs::copy_options::overwrite_existing);
        return d;
    }();
    return dir;
}

// Whether the readers are handed names relative to the folder (the fuzzer, which works in
// it) or whole paths (the regression tests, which must not move their process).
bool g_relative = false;

fs::path WriteInput(std::string_view bytes, const char* name) {
    const fs::path p = g_relative ? fs::path(name) : Folder() / name;
    std::ofstream(p, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p;
}

// The binary formats end in a checksum of everything before it; the harness appends the
// right one so that the fuzzer's mutations reach the parsing behind it.
fs::path WriteWithChecksum(std::string_view bytes, const char* name) {
    std::string with(bytes);
    const std::uint64_t sum = core::HashString(bytes);
    with.append(reinterpret_cast<const char*>(&sum), sizeof(sum));
    return WriteInput(with, name);
}

template <typename F>
void Refusing(F&& f) {
    try {
        f();
    } catch (const core::InputError&) {
        // The right answer to bad bytes.
    }
}

void Bvh(std::string_view bytes) {
    Refusing([&] {
        const mocap::BvhDocument doc = mocap::ParseBvh(bytes, "fuzz.bvh");
        const mocap::Clip clip = mocap::ClipFromDocument(doc, "fuzz", 0.01);
        (void)mocap::MapBodyParts(*clip.skeleton, "fuzz.bvh");
        (void)mocap::ComputeJointPositions(clip);
    });
}

void Manifest(std::string_view bytes) {
    Refusing([&] { (void)mocap::ReadManifest(WriteInput(bytes, "MANIFEST.tsv")); });
}

void Scene(std::string_view bytes) {
    Refusing([&] { (void)scene::LoadScene(WriteInput(bytes, "fuzz-scene.yaml")); });
}

void Batch(std::string_view bytes) {
    Refusing([&] { (void)batch::LoadBatch(WriteInput(bytes, "fuzz-batch.yaml")); });
}

void DbConfig(std::string_view bytes) {
    Refusing([&] { (void)motiondb::DatabaseConfig::FromYaml(WriteInput(bytes, "config.yaml")); });
}

void MotionDb(std::string_view bytes) {
    Refusing([&] { (void)motiondb::MotionDatabase::Load(WriteWithChecksum(bytes, "fuzz.mdb")); });
}

void Tolerance(std::string_view bytes) {
    Refusing([&] { (void)compare::LoadTolerances(WriteInput(bytes, "fuzz-tolerance.yaml")); });
}

void Roadmap(std::string_view bytes) {
    Refusing([&] { (void)planner::Roadmap::Load(WriteWithChecksum(bytes, "fuzz.roadmap")); });
}

}  // namespace

void WorkInTheHarnessFolder() {
    if (chdir(Folder().c_str()) != 0) std::abort();
    g_relative = true;
}

const std::vector<NamedHarness>& Harnesses() {
    static const std::vector<NamedHarness> all = {
        {"bvh", Bvh},         {"manifest", Manifest},  {"scene", Scene},
        {"batch", Batch},     {"db_config", DbConfig}, {"motion_db", MotionDb},
        {"roadmap", Roadmap}, {"tolerance", Tolerance}};
    return all;
}

Harness Find(std::string_view name) {
    for (const NamedHarness& h : Harnesses())
        if (name == h.name) return h.run;
    return nullptr;
}

}  // namespace mocapnav::fuzz
