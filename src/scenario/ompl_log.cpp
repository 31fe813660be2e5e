#include "scenario/ompl_log.h"

#include <unistd.h>

#include <map>

#include <fmt/format.h>
#include <ompl/base/PlannerStatus.h>

namespace mocapnav::scenario {
namespace {

std::string Hostname() {
    char name[256] = {};
    return gethostname(name, sizeof(name) - 1) == 0 ? name : "UNKNOWN";
}

}  // namespace

std::string OmplBenchmarkLog(const nlohmann::json& m) {
    const nlohmann::json planning = m.value("planning", nlohmann::json::object());
    const nlohmann::json counts = m.value("counts", nlohmann::json::object());
    const bool solved = planning.value("solved", false);
    const double learning = planning.value("learning_s", 0.0),
                 query = planning.value("query_s", 0.0),
                 smoothing = planning.value("smoothing_s", 0.0);
    std::string out = fmt::format("OMPL version {}\n", MOCAPNAV_OMPL_VERSION);
    out += fmt::format("Experiment {}\n", m.value("name", "NO_NAME"));
    out += "0 experiment properties\n";
    out += fmt::format("Running on {}\n", Hostname());
    const std::string finished = m.value("finished_utc", "1970-01-01T00:00:00Z");
    out += fmt::format("Starting at {}.000000\n", finished.substr(0, 19));
    out += fmt::format(
        "<<<|\nmocapnav scenario {} (scene file {}), reduced model of 5 boxes, "
        "Chainmail sampling, cubic Bezier local paths\n|>>>\n",
        m.value("name", ""), m.value("scene_file", ""));
    out += fmt::format("<<<|\n{}\n|>>>\n", m["machine"].value("cpu", "unknown"));
    out += fmt::format("{} is the random seed\n", m.value("seed", 0L));
    out += "60 seconds per run\n4096 MB per run\n1 runs per planner\n";
    out += fmt::format("{} seconds spent to collect the data\n", learning + query + smoothing);
    out += "1 enum type\nstatus";
    for (int i = 0; i < ompl::base::PlannerStatus::TYPE_COUNT; ++i) {
        out += fmt::format(
            "|{}", ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(i))
                       .asString());
    }
    out += "\n1 planners\n";
    out += fmt::format("geometric_{}\n", planning.value("planner", "chainmail-prm"));
    out += "0 common properties\n";
    // Property names sorted, as OMPL sorts them; values in the same order.
    const auto status =
        solved ? ompl::base::PlannerStatus::EXACT_SOLUTION : ompl::base::PlannerStatus::TIMEOUT;
    const std::map<std::string, std::string> run = {
        {"approximate solution BOOLEAN", "0"},
        {"chainmail repairs INTEGER", std::to_string(counts.value("chainmail_repairs", 0L))},
        {"collision checks INTEGER", std::to_string(counts.value("collision_checks", 0L))},
        {"correct solution BOOLEAN", solved ? "1" : "0"},
        {"graph motions INTEGER", std::to_string(counts.value("edges", 0L))},
        {"graph states INTEGER", std::to_string(counts.value("milestones", 0L))},
        {"learning time REAL", fmt::format("{}", learning)},
        {"query time REAL", fmt::format("{}", query)},
        {"simplification time REAL", fmt::format("{}", smoothing)},
        {"simplified solution length REAL",
         fmt::format("{}", planning.value("path_length_m", 0.0))},
        {"solution length REAL", fmt::format("{}", planning.value("raw_length_m", 0.0))},
        {"solved BOOLEAN", solved ? "1" : "0"},
        {"status ENUM", std::to_string(static_cast<int>(status))},
        {"time REAL", fmt::format("{}", learning + query)},
    };
    out += fmt::format("{} properties for each run\n", run.size());
    for (const auto& [name, value] : run) out += fmt::format("{}\n", name);
    out += "1 runs\n";
    for (const auto& [name, value] : run) out += fmt::format("{}; ", value);
    out += "\n.\n";
    return out;
}

}  // namespace mocapnav::scenario
