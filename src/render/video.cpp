#include "render/video.h"

#include "core/error.h"
#include "core/plugin.h"
#include "render/video_backend.h"

namespace mocapnav::render {

struct VideoEncoder::State {
    void* encoder = nullptr;
};

VideoEncoder::VideoEncoder(const std::filesystem::path& path, int width, int height,
                           const VideoSettings& settings)
    : state_(std::make_unique<State>()) {
    Outcome outcome;
    state_->encoder = Backend().open_encoder(path, width, height, settings, outcome);
    Rethrow(outcome);
}

VideoEncoder::~VideoEncoder() {
    if (state_->encoder) Backend().close_encoder(state_->encoder);
}

void VideoEncoder::AddFrame(const std::uint8_t* rgb) {
    Outcome outcome;
    Backend().add_frame(state_->encoder, rgb, outcome);
    Rethrow(outcome);
}

void VideoEncoder::Finish() {
    Outcome outcome;
    Backend().finish(state_->encoder, outcome);
    Rethrow(outcome);
}

int VideoEncoder::frames() const { return Backend().encoded_frames(state_->encoder); }

VideoInfo ProbeVideo(const std::filesystem::path& path) {
    Outcome outcome;
    VideoInfo info = Backend().probe(path, outcome);
    Rethrow(outcome);
    return info;
}

const VideoBackend& Backend() {
    static const VideoBackend* backend = [] {
        using Entry = const VideoBackend* (*)();
        return reinterpret_cast<Entry>(core::PluginSymbol("libav", kVideoBackendSymbol))();
    }();
    return *backend;
}

void Rethrow(const Outcome& outcome) {
    if (outcome.kind == Outcome::kInput) throw core::InputError(outcome.message);
    if (outcome.kind == Outcome::kInternal) throw core::InternalError(outcome.message);
}

}  // namespace mocapnav::render
