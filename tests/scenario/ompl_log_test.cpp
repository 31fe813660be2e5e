// mocapnav's planning log against a log OMPL itself writes: ompl::tools::Benchmark runs a
// small planning problem, and both logs must have the same structure line by line (the
// header lines, the status enum, the property declarations, one run of "; "-separated values,
// the closing dot), which is what ompl_benchmark_statistics.py parses.

#include <algorithm>
#include <cctype>
#include <sstream>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "scenario/ompl_log.h"

namespace mocapnav::scenario {
namespace {

std::vector<std::string> Lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

// The shape of a header line: its words with numbers replaced.
std::string Shape(const std::string& line) {
    std::string out;
    for (size_t i = 0; i < line.size();) {
        if (std::isdigit(static_cast<unsigned char>(line[i]))) {
            while (i < line.size() &&
                   (std::isdigit(static_cast<unsigned char>(line[i])) || line[i] == '.' ||
                    line[i] == 'e' || line[i] == '-' || line[i] == '+'))
                ++i;
            out += '#';
        } else {
            out += line[i++];
        }
    }
    return out;
}

std::string OmplOwnLog() {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
    space->setBounds(0, 1);
    ompl::geometric::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ompl::base::State*) { return true; });
    ompl::base::ScopedState<> start(space), goal(space);
    start[0] = start[1] = 0.1;
    goal[0] = goal[1] = 0.9;
    ss.setStartAndGoalStates(start, goal);
    ompl::tools::Benchmark b(ss, "reference");
    b.addPlanner(std::make_shared<ompl::geometric::PRM>(ss.getSpaceInformation()));
    ompl::tools::Benchmark::Request req(0.05, 1024, 1, 0.05, false, false, true);
    b.benchmark(req);
    std::ostringstream out;
    b.saveResultsToStream(out);
    return out.str();
}

TEST(OmplLog, HasTheStructureOfOmplsOwnBenchmarkLog) {
    const nlohmann::json metrics = {{"name", "walk-around"},
                                    {"scene_file", "scenes/walk-around.yaml"},
                                    {"seed", 1},
                                    {"finished_utc", "2026-12-13T21:00:00Z"},
                                    {"machine", {{"cpu", "test CPU"}}},
                                    {"planning",
                                     {{"planner", "chainmail-prm"},
                                      {"solved", true},
                                      {"learning_s", 0.012},
                                      {"query_s", 0.001},
                                      {"smoothing_s", 0.0004},
                                      {"path_length_m", 8.4},
                                      {"raw_length_m", 9.1}}},
                                    {"counts",
                                     {{"milestones", 250},
                                      {"edges", 900},
                                      {"collision_checks", 21000},
                                      {"chainmail_repairs", 0}}}};
    const auto ours = Lines(OmplBenchmarkLog(metrics));
    const auto theirs = Lines(OmplOwnLog());
    // Header: the same lines in the same order, up to the planner's name (text between the
    // <<<| |>>> markers is free-form).
    size_t i = 0, j = 0;
    auto skip_block = [](const std::vector<std::string>& v, size_t& k) {
        if (v[k] != "<<<|") return;
        while (v[k] != "|>>>") ++k;
    };
    for (; i < ours.size() && j < theirs.size(); ++i, ++j) {
        skip_block(ours, i);
        skip_block(theirs, j);
        if (theirs[j].find(" planners") != std::string::npos) break;
        if (theirs[j].rfind("Experiment", 0) == 0 || theirs[j].rfind("Running on", 0) == 0 ||
            theirs[j].rfind("Starting at", 0) == 0 || theirs[j].rfind("OMPL version", 0) == 0) {
            EXPECT_EQ(ours[i].substr(0, 8), theirs[j].substr(0, 8));
        } else {
            EXPECT_EQ(Shape(ours[i]), Shape(theirs[j])) << "line " << i;
        }
    }
    ASSERT_LT(i, ours.size());
    EXPECT_EQ(Shape(ours[i]), Shape(theirs[j]));  // "N planners"
    // The planner: name, common properties, property declarations "name TYPE", runs.
    auto declaration = [](const std::string& l) {  // "name words TYPE"
        const size_t space = l.rfind(' ');
        if (space == std::string::npos || space == 0) return false;
        const std::string type = l.substr(space + 1);
        if (type != "REAL" && type != "INTEGER" && type != "BOOLEAN" && type != "ENUM")
            return false;
        return std::all_of(l.begin(), l.begin() + static_cast<long>(space),
                           [](char c) { return (c >= 'a' && c <= 'z') || c == ' '; });
    };
    size_t k = i + 2;
    const int common = std::stoi(ours[k]);
    k += 1 + static_cast<size_t>(common);
    ASSERT_NE(ours[k].find("properties for each run"), std::string::npos);
    const int props = std::stoi(ours[k]);
    for (int p = 1; p <= props; ++p)
        EXPECT_TRUE(declaration(ours[k + static_cast<size_t>(p)]))
            << ours[k + static_cast<size_t>(p)];
    k += static_cast<size_t>(props) + 1;
    EXPECT_EQ(ours[k], "1 runs");
    const std::string& run = ours[k + 1];
    EXPECT_EQ(static_cast<int>(std::count(run.begin(), run.end(), ';')), props);
    EXPECT_EQ(ours[k + 2], ".");
    // OMPL's own log declares its properties the same way.
    bool found_time = false;
    for (const auto& l : theirs) found_time = found_time || l == "time REAL";
    EXPECT_TRUE(found_time);
}

}  // namespace
}  // namespace mocapnav::scenario
