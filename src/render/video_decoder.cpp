#include "render/video_decoder.h"

#include "render/video_backend.h"

namespace mocapnav::render {

struct VideoDecoder::State {
    void* decoder = nullptr;
};

VideoDecoder::VideoDecoder(const std::filesystem::path& path) : state_(std::make_unique<State>()) {
    Outcome outcome;
    state_->decoder = Backend().open_decoder(path, outcome);
    Rethrow(outcome);
}

VideoDecoder::~VideoDecoder() {
    if (state_->decoder) Backend().close_decoder(state_->decoder);
}

int VideoDecoder::width() const { return Backend().decoder_width(state_->decoder); }
int VideoDecoder::height() const { return Backend().decoder_height(state_->decoder); }

bool VideoDecoder::Next(std::vector<std::uint8_t>& rgb) {
    Outcome outcome;
    const bool got = Backend().next_frame(state_->decoder, rgb, outcome);
    Rethrow(outcome);
    return got;
}

}  // namespace mocapnav::render
