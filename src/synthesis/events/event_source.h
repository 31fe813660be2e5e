#pragma once
// The jump and bend examples the event controllers draw on.

#include <string>

#include "motiondb/motion_example.h"
#include "synthesis/frames/synth_frame.h"

namespace mocapnav::synthesis {

// A jump or bend example of the database whose clip can drive the character.
struct EventSource {
    std::string label;
    const SourceMotion* motion = nullptr;
    motiondb::ExampleWindow window;
    motiondb::ExampleParams params;
};

}  // namespace mocapnav::synthesis
