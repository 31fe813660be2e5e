#include "app/commands.h"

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

}  // namespace mocapnav::app
