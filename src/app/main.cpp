// mocapnav: motion-capture based navigation for virtual characters (Arenas-Mena, Hayet and
// Esteves 2012, reproduced and extended). The one place that wires all stages together.

#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "core/error.h"
#include "core/log.h"

int main(int argc, char** argv) {
    using namespace mocapnav;
    CLI::App app{"mocapnav: plan, classify and synthesize character motion from motion capture"};
    app.require_subcommand(1);
    std::string log_level = "info";
    app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off");
    app.parse_complete_callback([&] { core::SetLogLevel(log_level); });
    app::AddClipCommands(app);
    app::AddDbCommands(app);
    app::AddPlanCommand(app);
    app::AddRunCommand(app);
    app::AddRenderCommand(app);
    app::AddBatchCommands(app);
    app::AddScenesCommands(app);
    app::AddBenchCommands(app);
    app::AddCompareCommand(app);
    core::InstallInterruptHandler();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const core::InputError& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    } catch (const core::Interrupted&) {
        std::fprintf(stderr, "interrupted: nothing half-written was left behind\n");
        return 130;
    } catch (const core::InternalError& e) {
        std::fprintf(stderr, "internal error (a bug in mocapnav, please report it): %s\n",
                     e.what());
        return 3;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return app::ExitCode();
}
