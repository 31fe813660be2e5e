#include "render/video_decoder.h"

#include <fmt/format.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include "core/error.h"
#include "render/av_error.h"

namespace mocapnav::render {

struct VideoDecoder::State {
    std::filesystem::path path;
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    SwsContext* sws = nullptr;
    AVPacket* packet = nullptr;
    AVFrame* frame = nullptr;
    int stream = -1;
    long decoded = 0;
    bool draining = false, done = false;

    ~State() {
        sws_freeContext(sws);
        av_frame_free(&frame);
        av_packet_free(&packet);
        avcodec_free_context(&codec);
        avformat_close_input(&format);
    }
    [[noreturn]] void Fail(const std::string& what, int code) const {
        throw core::InputError({path.string()}, fmt::format("{}: {}", what, AvError(code)));
    }
};

VideoDecoder::VideoDecoder(const std::filesystem::path& path) : state_(std::make_unique<State>()) {
    State& s = *state_;
    s.path = path;
    int ret = avformat_open_input(&s.format, path.c_str(), nullptr, nullptr);
    if (ret < 0) s.Fail("cannot open the video", ret);
    if ((ret = avformat_find_stream_info(s.format, nullptr)) < 0)
        s.Fail("cannot read the video's streams", ret);
    const AVCodec* decoder = nullptr;
    s.stream = av_find_best_stream(s.format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
    if (s.stream < 0 || !decoder) throw core::InputError({path.string()}, "no video stream");
    s.codec = avcodec_alloc_context3(decoder);
    if (!s.codec) throw core::InternalError("avcodec_alloc_context3 failed");
    avcodec_parameters_to_context(s.codec, s.format->streams[s.stream]->codecpar);
    s.codec->thread_count = 0;  // FFmpeg picks
    if ((ret = avcodec_open2(s.codec, decoder, nullptr)) < 0)
        s.Fail("cannot open the decoder", ret);
    if (s.codec->width <= 0 || s.codec->height <= 0)
        throw core::InputError({path.string()}, "the video has no frame size");
    s.packet = av_packet_alloc();
    s.frame = av_frame_alloc();
}

VideoDecoder::~VideoDecoder() = default;

int VideoDecoder::width() const { return state_->codec->width; }
int VideoDecoder::height() const { return state_->codec->height; }

bool VideoDecoder::Next(std::vector<std::uint8_t>& rgb) {
    State& s = *state_;
    while (!s.done) {
        const int got = avcodec_receive_frame(s.codec, s.frame);
        if (got == 0) {
            const int w = s.frame->width, h = s.frame->height;
            if (w != s.codec->width || h != s.codec->height)
                throw core::InputError({s.path.string()},
                                       fmt::format("frame {} is {}x{}, the video {}x{}", s.decoded,
                                                   w, h, s.codec->width, s.codec->height));
            s.sws =
                sws_getCachedContext(s.sws, w, h, static_cast<AVPixelFormat>(s.frame->format), w, h,
                                     AV_PIX_FMT_RGB24, SWS_BICUBIC, nullptr, nullptr, nullptr);
            if (!s.sws) throw core::InputError({s.path.string()}, "unsupported pixel format");
            rgb.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
            std::uint8_t* dst[1] = {rgb.data()};
            const int stride[1] = {3 * w};
            sws_scale(s.sws, s.frame->data, s.frame->linesize, 0, h, dst, stride);
            av_frame_unref(s.frame);
            ++s.decoded;
            return true;
        }
        if (got == AVERROR_EOF) {
            s.done = true;
            break;
        }
        if (got != AVERROR(EAGAIN)) s.Fail(fmt::format("cannot decode frame {}", s.decoded), got);
        if (s.draining) {
            s.done = true;
            break;
        }
        const int read = av_read_frame(s.format, s.packet);
        if (read == AVERROR_EOF) {
            s.draining = true;
            avcodec_send_packet(s.codec, nullptr);  // flush the frames it holds
            continue;
        }
        if (read < 0) s.Fail(fmt::format("cannot read the packet of frame {}", s.decoded), read);
        if (s.packet->stream_index == s.stream) {
            const int sent = avcodec_send_packet(s.codec, s.packet);
            av_packet_unref(s.packet);
            if (sent < 0 && sent != AVERROR(EAGAIN))
                s.Fail(fmt::format("corrupt data at frame {}", s.decoded), sent);
        } else {
            av_packet_unref(s.packet);
        }
    }
    return false;
}

}  // namespace mocapnav::render
