// mocapnav scenes generate --family NAME --count N --seed S -o DIR: scene families with the
// expectations their geometry implies, and a batch file that checks them.

#include <cstdio>

#include <fmt/format.h>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "scenario/pipeline.h"
#include "scene/scene.h"
#include "scenegen/scene_families.h"
#include "scenegen/steerbench_import.h"

namespace mocapnav::app {
namespace {

struct GenerateOptions {
    std::string family, output = "scenes_out";
    int count = 10, characters = 100;
    long seed = 1;
    double stature = 0;
    DataOptions data;
};

void RunGenerate(const GenerateOptions& o) {
    if (o.seed < 0) throw core::InputError(fmt::format("--seed {}: expected 0 or more", o.seed));
    // The expectations use the character's box model: measured from its clip when the data is
    // there, else the CMU proportions at --stature (default 1.57 m).
    const Character character =
        o.stature > 0 ? CharacterFromStature(o.stature) : ResolveCharacter(o.data);
    // "all": the count shared among the families, in one folder and one batch file.
    std::vector<scenegen::SceneSpec> scenes;
    const auto& names = scenegen::FamilyNames();
    const bool all = o.family == "all";
    const int families = all ? static_cast<int>(names.size()) : 1;
    for (int k = 0; k < families; ++k) {
        const int share = all ? o.count / families + (k < o.count % families ? 1 : 0) : o.count;
        if (share == 0) continue;
        auto part = scenegen::GenerateFamily(all ? names[static_cast<size_t>(k)] : o.family, share,
                                             static_cast<std::uint64_t>(o.seed),
                                             character.box_model, o.characters);
        for (auto& scene : part) scenes.push_back(std::move(scene));
    }
    scenegen::WriteFamily(scenes, o.family, o.output);
    std::printf("wrote %zu %s scenes and batch.yaml into %s (expectations for %s)\n", scenes.size(),
                o.family.c_str(), o.output.c_str(), character.source.c_str());
}

struct ImportOptions {
    std::string xml, output = "scene.yaml";
    scenegen::SteerBenchImport import;
};

// Writes the scene, then reads it back as any scene is read: a character the test case puts
// inside an obstacle or another is an error here, and the file is not left behind.
void RunImport(const ImportOptions& o) {
    const scenegen::SceneSpec spec = scenegen::ImportSteerBench(o.xml, o.import);
    const std::filesystem::path out = o.output, checking = out.string() + ".checking.yaml";
    core::WriteFileAtomic(checking, scenegen::ToYaml(spec));
    try {
        scene::LoadScene(checking);
    } catch (...) {
        std::filesystem::remove(checking);
        throw;
    }
    std::filesystem::rename(checking, out);
    std::printf("wrote %s: %zu characters, %zu obstacles, floor %.1f x %.1f m\n",
                out.string().c_str(), spec.agents.size(), spec.obstacles.size(),
                spec.floor_max.x() - spec.floor_min.x(), spec.floor_max.y() - spec.floor_min.y());
}

}  // namespace

void AddScenesCommands(CLI::App& app) {
    auto* scenes = app.add_subcommand("scenes", "generated scene families");
    scenes->require_subcommand(1);
    static GenerateOptions o;
    auto* cmd = scenes->add_subcommand(
        "generate",
        "N scene files of a family, each with the behaviours its geometry implies, "
        "and a batch file");
    cmd->add_option("--family", o.family,
                    fmt::format("{}, or all (the count shared among them), or crowd (--characters "
                                "in each scene)",
                                fmt::join(scenegen::FamilyNames(), ", ")))
        ->required();
    cmd->add_option("--count", o.count, "scenes to write (default 10)");
    cmd->add_option("--seed", o.seed, "seed of the family (default 1)");
    cmd->add_option("--characters", o.characters, "characters in each crowd scene (default 100)");
    cmd->add_option("-o,--output", o.output, "output folder");
    cmd->add_option("--stature", o.stature,
                    "size the box model for this stature instead of the character clip");
    AddDataOptions(*cmd, o.data);
    cmd->callback([] { RunGenerate(o); });

    static ImportOptions io;
    auto* imp = scenes->add_subcommand(
        "import", "a SteerBench test case (SteerSuite XML) as a scene file of many characters");
    imp->add_option("xml", io.xml, "the test case")->required()->check(CLI::ExistingFile);
    imp->add_option("-o,--output", io.output, "the scene file to write (default scene.yaml)");
    imp->add_option("--scale", io.import.scale, "metres per SteerSuite unit (default 1)");
    imp->add_option("--seed", io.import.seed, "places the agents of agent regions (default 1)");
    imp->callback([] { RunImport(io); });
}

}  // namespace mocapnav::app
