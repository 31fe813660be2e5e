#pragma once
// Internal to render/: the entry points of the FFmpeg plugin (libmocapnav_libav.so,
// render/libav_plugin.cpp), which video.cpp and video_decoder.cpp load on first use
// (core/plugin.h says why). No exception crosses the boundary: each entry point reports a
// failure in its Outcome, and the caller throws it as its own core::InputError or
// core::InternalError.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "render/video.h"

namespace mocapnav::render {

struct Outcome {
    enum Kind { kOk, kInput, kInternal } kind = kOk;
    std::string message;  // the error's what(): "file: message"
};

struct VideoBackend {
    // An encoder writing `path` (atomically, as VideoEncoder promises); null on failure.
    void* (*open_encoder)(const std::filesystem::path& path, int width, int height,
                          const VideoSettings& settings, Outcome& outcome);
    void (*add_frame)(void* encoder, const std::uint8_t* rgb, Outcome& outcome);
    void (*finish)(void* encoder, Outcome& outcome);
    int (*encoded_frames)(const void* encoder);
    void (*close_encoder)(void* encoder);  // an unfinished file is removed

    void* (*open_decoder)(const std::filesystem::path& path, Outcome& outcome);
    int (*decoder_width)(const void* decoder);
    int (*decoder_height)(const void* decoder);
    bool (*next_frame)(void* decoder, std::vector<std::uint8_t>& rgb, Outcome& outcome);
    void (*close_decoder)(void* decoder);

    VideoInfo (*probe)(const std::filesystem::path& path, Outcome& outcome);
};

// The symbol the plugin exports: `const VideoBackend* mocapnav_video_backend()`.
inline constexpr const char* kVideoBackendSymbol = "mocapnav_video_backend";
// The backend, loaded on first use (throws core::InputError when the plugin cannot be).
const VideoBackend& Backend();
// Throws what `outcome` holds, if anything.
void Rethrow(const Outcome& outcome);

}  // namespace mocapnav::render
