// mocapnav compare BASELINE CANDIDATE [-o DIR] [--tolerance FILE.yaml] [--accept] [--json]: a
// candidate's renders and outputs against a baseline's, with a verdict a CI can act on (exit status
// 0 within tolerance, warnings included; 1 a regression; 2 bad input).

#include <cstdio>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "compare/accept.h"
#include "compare/comparison.h"
#include "compare/triage_page.h"
#include "core/atomic_file.h"

namespace mocapnav::app {
namespace {

struct CompareCli {
    std::string baseline, candidate, output = "compare_out", tolerance, machine;
    bool json = false, accept = false;
};

// A word for a shell command line, quoted when it needs to be.
std::string ShellWord(const std::string& w) {
    if (!w.empty() && w.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-./=:+,@") == std::string::npos)
        return w;
    std::string q = "'";
    for (char c : w) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

std::string AcceptCommand(const CompareCli& o) {
    std::string cmd = "mocapnav compare " + ShellWord(o.baseline) + " " + ShellWord(o.candidate);
    if (!o.tolerance.empty()) cmd += " --tolerance " + ShellWord(o.tolerance);
    return cmd + " --accept";
}

// Lists what accepting changes, then does it.
void Accept(const CompareCli& o) {
    const auto changes = compare::PlanAccept(o.baseline, o.candidate);
    int n[3] = {};
    for (const auto& c : changes) {
        ++n[c.kind];
        std::printf("  %-6s %s\n", compare::AcceptKindName(c.kind),
                    (std::filesystem::path(o.baseline) / c.relative).string().c_str());
    }
    compare::ApplyAccept(changes, o.baseline, o.candidate);
    std::printf("accepted: %s now holds the candidate (%d added, %d updated, %d removed)\n",
                o.baseline.c_str(), n[compare::AcceptChange::kAdd],
                n[compare::AcceptChange::kUpdate], n[compare::AcceptChange::kRemove]);
}

void PrintSummary(const compare::Comparison& c) {
    for (const auto& s : c.scenarios) {
        std::printf("%-20s %-5s %zu frames\n", s.name.c_str(), s.status.c_str(), s.frames.size());
        for (const auto& check : s.checks) {
            if (check.status == "pass") continue;
            std::printf("    %-5s %-28s %s\n", check.status.c_str(), check.name.c_str(),
                        check.message.c_str());
        }
    }
    std::printf("compare: %s (%zu scenarios, %.1f s)\n", c.status.c_str(), c.scenarios.size(),
                c.seconds);
}

compare::Comparison CompareAndPublish(const CompareCli& o, bool quiet) {
    compare::CompareOptions opts;
    opts.baseline = o.baseline;
    opts.candidate = o.candidate;
    opts.output = o.output;
    opts.machine = o.machine;
    if (!o.tolerance.empty()) opts.tolerances = compare::LoadTolerances(o.tolerance);
    const compare::Comparison c = compare::Compare(opts);
    const std::string json = c.ToJson().dump(2) + "\n";
    core::WriteFileAtomic(opts.output / "compare.json", json);
    core::WriteFileAtomic(opts.output / "junit.xml", c.ToJunit());
    compare::WriteTriagePage(c, AcceptCommand(o), opts.output);
    if (quiet) {
        std::fputs(json.c_str(), stdout);
    } else {
        PrintSummary(c);
        std::printf("  %s/index.html, compare.json, junit.xml\n", o.output.c_str());
    }
    return c;
}

void RunCompare(const CompareCli& o) {
    if (o.accept && !std::filesystem::exists(o.baseline)) {
        std::printf("compare: no baseline at %s yet; accepting the candidate as it\n",
                    o.baseline.c_str());
        Accept(o);
        return;
    }
    const compare::Comparison c = CompareAndPublish(o, o.json);
    if (o.accept) {
        Accept(o);  // an accepted regression is the new baseline, not a failure
        return;
    }
    if (c.status == "fail") ExitCode() = 1;
}

}  // namespace

std::string CompareWithBaseline(const std::string& baseline, const std::string& output,
                                const std::string& tolerance) {
    CompareCli o;
    o.baseline = baseline;
    o.candidate = output;
    o.output = (std::filesystem::path(output) / "compare").string();
    o.tolerance = tolerance;
    std::printf("compare with the baseline %s:\n", baseline.c_str());
    return CompareAndPublish(o, false).status;
}

void AddCompareCommand(CLI::App& app) {
    static CompareCli o;
    auto* cmd = app.add_subcommand(
        "compare", "compare a candidate's renders and outputs with a baseline's (CI regressions)");
    cmd->add_option("baseline", o.baseline,
                    "batch output folder, scenario folder, folder of frames or one image")
        ->required();
    cmd->add_option("candidate", o.candidate, "the same kind of thing, to check")->required();
    cmd->add_option("-o,--output", o.output, "where compare.json, junit.xml and diff/ go");
    cmd->add_option("--tolerance", o.tolerance, "tolerance YAML (default: the built-in levels)")
        ->check(CLI::ExistingFile);
    cmd->add_option("--machine", o.machine,
                    "machine name the tolerance file's overrides match (default: this host's)");
    cmd->add_flag("--json", o.json, "print compare.json instead of the summary");
    cmd->add_flag("--accept", o.accept,
                  "then copy the candidate over the baseline (what compare reads), listing what "
                  "changes");
    cmd->callback([] { RunCompare(o); });
}

}  // namespace mocapnav::app
