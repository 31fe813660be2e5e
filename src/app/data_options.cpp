#include "app/commands.h"

#include <fmt/format.h>

#include "planner/planner_settings.h"

namespace mocapnav::app {

void AddDataOptions(CLI::App& cmd, DataOptions& data) {
    cmd.add_option("--mocap", data.mocap,
                   "CMU clip folder with MANIFEST.tsv (default: $MOCAPNAV_MOCAP, then data/cmu)");
    cmd.add_option("--data", data.data,
                   "collections to use, comma-separated: cmu, accad, extra (default: cmu and, "
                   "when found, accad; 'cmu' alone is the paper's data)");
    cmd.add_option("--accad", data.accad,
                   "ACCAD clip folder (default: $MOCAPNAV_ACCAD, then 'accad' beside the CMU "
                   "folder)");
    cmd.add_flag("--with-extra", data.with_extra,
                 "also use the extra clips (Bandai Namco CC BY-NC 4.0, SFU research-only): not for "
                 "commercial use");
    cmd.add_option(
        "--extra", data.extra,
        "extra clip folder (default: $MOCAPNAV_EXTRA, then 'extra' beside the CMU folder)");
}

void AddPlanningBudgetOptions(CLI::App& cmd, double& seconds, double& megabytes) {
    const planner::PlannerSettings defaults;
    cmd.add_option("--max-planning-s", seconds,
                   fmt::format("wall-clock budget of the planning, roadmap included (default {:g}; "
                               "0: none)",
                               defaults.max_planning_s))
        ->check(CLI::Range(0.0, 1e6));
    cmd.add_option("--max-planning-mb", megabytes,
                   fmt::format("memory the planning may take, in MB (default {:g}; 0: none)",
                               defaults.max_planning_mb))
        ->check(CLI::Range(0.0, 1e7));
}

}  // namespace mocapnav::app
