// The FFmpeg plugin (libmocapnav_libav.so): every use of libavformat, libavcodec and
// libswscale in mocapnav, behind render/video_backend.h. Loaded on first use, so a command
// that writes no video does not pay for FFmpeg's 136 shared libraries.

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "core/atomic_file.h"
#include "core/error.h"
#include "render/av_error.h"
#include "render/video_backend.h"

namespace mocapnav::render {
namespace {

struct Encoder {
    std::filesystem::path target;
    std::unique_ptr<core::TempFile> temp;
    int width = 0, height = 0;          // of the frames given
    int out_width = 0, out_height = 0;  // of the frames written
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    AVFrame* frame = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* sws = nullptr;
    long next_pts = 0;
    bool finished = false;

    [[noreturn]] void Fail(const std::string& what, int code) const {
        throw core::InputError({target.string()},
                               fmt::format("video: {}: {}", what, AvError(code)));
    }

    // Sends `f` (nullptr to flush) and writes every packet the encoder gives back.
    void Encode(const AVFrame* f) {
        int ret = avcodec_send_frame(codec, f);
        if (ret < 0) Fail("encoding a frame", ret);
        while ((ret = avcodec_receive_packet(codec, packet)) >= 0) {
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            const int w = av_interleaved_write_frame(format, packet);
            av_packet_unref(packet);
            if (w < 0) Fail("writing a packet", w);
        }
        if (ret != AVERROR(EAGAIN) && ret != AVERROR_EOF) Fail("receiving a packet", ret);
    }

    ~Encoder() {
        if (sws) sws_freeContext(sws);
        av_frame_free(&frame);
        av_packet_free(&packet);
        avcodec_free_context(&codec);
        if (format) {
            if (format->pb) avio_closep(&format->pb);
            avformat_free_context(format);
        }
    }
};

// The encoder of a format: x264 (or any H.264), VP9 or animated WebP.
const AVCodec* FindEncoder(VideoFormat kind) {
    if (kind == VideoFormat::kMp4H264) {
        const AVCodec* encoder = avcodec_find_encoder_by_name("libx264");
        return encoder ? encoder : avcodec_find_encoder(AV_CODEC_ID_H264);
    }
    return avcodec_find_encoder_by_name(kind == VideoFormat::kWebmVp9 ? "libvpx-vp9"
                                                                      : "libwebp_anim");
}

// The codec context: size, rate, BT.709 colour, and each format's quality settings.
void OpenCodec(Encoder& s, const AVCodec* encoder, const VideoSettings& settings, AVRational rate) {
    const VideoFormat kind = settings.format;
    s.codec = avcodec_alloc_context3(encoder);
    s.codec->width = s.out_width;
    s.codec->height = s.out_height;
    s.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    s.codec->time_base = av_inv_q(rate);
    s.codec->framerate = rate;
    s.codec->gop_size = static_cast<int>(std::lround(2 * settings.fps));
    s.codec->thread_count = settings.threads;
    if (s.format->oformat->flags & AVFMT_GLOBALHEADER)
        s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    s.codec->color_primaries = AVCOL_PRI_BT709;
    s.codec->color_trc = AVCOL_TRC_BT709;
    s.codec->colorspace = AVCOL_SPC_BT709;
    s.codec->color_range = AVCOL_RANGE_MPEG;
    if (kind == VideoFormat::kMp4H264) {
        av_opt_set(s.codec->priv_data, "preset", settings.preset.c_str(), 0);
        av_opt_set(s.codec->priv_data, "crf", std::to_string(settings.crf).c_str(), 0);
    } else if (kind == VideoFormat::kWebmVp9) {
        // Constant quality at libvpx's fastest settings: a batch encodes while it renders.
        av_opt_set(s.codec->priv_data, "deadline", "realtime", 0);
        av_opt_set(s.codec->priv_data, "cpu-used", "8", 0);
        av_opt_set(s.codec->priv_data, "crf", std::to_string(settings.crf + 12).c_str(), 0);
        s.codec->bit_rate = 0;
    } else {
        av_opt_set(s.codec->priv_data, "quality", "55", 0);
    }
    if (const int ret = avcodec_open2(s.codec, encoder, nullptr); ret < 0)
        s.Fail(fmt::format("opening the {} encoder", encoder->name), ret);
}

// The stream, the file and its header, then the frame the pictures are converted into.
void OpenStream(Encoder& s, VideoFormat kind, AVRational rate) {
    s.stream = avformat_new_stream(s.format, nullptr);
    s.stream->time_base = s.codec->time_base;
    s.stream->avg_frame_rate = rate;
    avcodec_parameters_from_context(s.stream->codecpar, s.codec);
    int ret = avio_open(&s.format->pb, s.temp->path().c_str(), AVIO_FLAG_WRITE);
    if (ret < 0) s.Fail("opening the file", ret);
    AVDictionary* options = nullptr;
    if (kind == VideoFormat::kMp4H264) av_dict_set(&options, "movflags", "+faststart", 0);
    if (kind == VideoFormat::kAnimatedWebp) av_dict_set(&options, "loop", "0", 0);  // forever
    ret = avformat_write_header(s.format, &options);
    av_dict_free(&options);
    if (ret < 0) s.Fail("writing the header", ret);
    s.frame = av_frame_alloc();
    s.frame->format = AV_PIX_FMT_YUV420P;
    s.frame->width = s.out_width;
    s.frame->height = s.out_height;
    if ((ret = av_frame_get_buffer(s.frame, 0)) < 0) s.Fail("allocating a frame", ret);
    s.packet = av_packet_alloc();
}

// The RGB to YUV converter: BT.709 limited range, as players assume for HD H.264 without
// colour tags; area-averaged when the video is smaller than the frames.
void OpenConverter(Encoder& s, const std::filesystem::path& path) {
    s.sws = sws_getContext(s.width, s.height, AV_PIX_FMT_RGB24, s.out_width, s.out_height,
                           AV_PIX_FMT_YUV420P, s.out_width < s.width ? SWS_AREA : SWS_BILINEAR,
                           nullptr, nullptr, nullptr);
    if (!s.sws)
        throw core::InputError({path.string()}, "video: cannot create the RGB to YUV converter");
    sws_setColorspaceDetails(s.sws, sws_getCoefficients(SWS_CS_ITU709), 1,
                             sws_getCoefficients(SWS_CS_ITU709), 0, 0, 1 << 16, 1 << 16);
}

std::unique_ptr<Encoder> OpenEncoder(const std::filesystem::path& path, int width, int height,
                                     const VideoSettings& settings) {
    auto encoder_state = std::make_unique<Encoder>();
    Encoder& s = *encoder_state;
    s.target = path;
    s.width = width;
    s.height = height;
    if (width <= 0 || height <= 0 || width % 2 || height % 2) {
        throw core::InputError(
            {path.string()},
            fmt::format("video size {}x{}: yuv420p needs even sides", width, height));
    }
    if (!(settings.fps > 0)) throw core::InputError({path.string()}, "video: fps must be positive");
    std::filesystem::create_directories(path.parent_path().empty() ? "." : path.parent_path());
    s.temp = std::make_unique<core::TempFile>(path);
    av_log_set_level(AV_LOG_ERROR);  // x264's statistics are noise in a batch log
    s.out_width = width;
    s.out_height = height;
    if (settings.max_width > 0 && settings.max_width < width) {
        s.out_width = settings.max_width & ~1;
        s.out_height = std::max(
            2,
            static_cast<int>(std::lround(static_cast<double>(height) * s.out_width / width)) & ~1);
    }
    const VideoFormat kind = settings.format;
    const char* container = kind == VideoFormat::kMp4H264   ? "mp4"
                            : kind == VideoFormat::kWebmVp9 ? "webm"
                                                            : "webp";
    const int ret =
        avformat_alloc_output_context2(&s.format, nullptr, container, s.temp->path().c_str());
    if (ret < 0) s.Fail(fmt::format("creating the {} container", container), ret);
    const AVCodec* encoder = FindEncoder(kind);
    if (!encoder) {
        throw core::InputError({path.string()},
                               fmt::format("video: FFmpeg has no encoder for {}", container));
    }
    const AVRational rate = av_d2q(settings.fps, 100000);
    OpenCodec(s, encoder, settings, rate);
    OpenStream(s, kind, rate);
    OpenConverter(s, path);
    return encoder_state;
}

void AddFrame(Encoder& s, const std::uint8_t* rgb) {
    if (s.finished) throw core::InternalError("video: frame added after Finish()");
    int ret = av_frame_make_writable(s.frame);
    if (ret < 0) s.Fail("preparing a frame", ret);
    const std::uint8_t* src[1] = {rgb};
    const int stride[1] = {3 * s.width};
    sws_scale(s.sws, src, stride, 0, s.height, s.frame->data, s.frame->linesize);
    s.frame->pts = s.next_pts++;
    s.Encode(s.frame);
}

void Finish(Encoder& s) {
    if (s.finished) return;
    s.Encode(nullptr);
    const int ret = av_write_trailer(s.format);
    if (ret < 0) s.Fail("writing the trailer", ret);
    avio_closep(&s.format->pb);
    s.temp->Commit();
    s.finished = true;
}

VideoInfo Probe(const std::filesystem::path& path) {
    AVFormatContext* format = nullptr;
    int ret = avformat_open_input(&format, path.c_str(), nullptr, nullptr);
    if (ret < 0) {
        throw core::InputError({path.string()},
                               fmt::format("cannot open the video: {}", AvError(ret)));
    }
    VideoInfo info;
    ret = avformat_find_stream_info(format, nullptr);
    const int index =
        ret < 0 ? ret : av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
    if (index < 0) {
        avformat_close_input(&format);
        throw core::InputError({path.string()}, "no video stream");
    }
    const AVStream* st = format->streams[index];
    info.width = st->codecpar->width;
    info.height = st->codecpar->height;
    info.codec = avcodec_get_name(st->codecpar->codec_id);
    const char* pf = av_get_pix_fmt_name(static_cast<AVPixelFormat>(st->codecpar->format));
    info.pixel_format = pf ? pf : "";
    info.fps = av_q2d(st->avg_frame_rate);
    info.duration_s = format->duration > 0 ? static_cast<double>(format->duration) / AV_TIME_BASE
                                           : st->duration * av_q2d(st->time_base);
    AVPacket* packet = av_packet_alloc();
    while (av_read_frame(format, packet) >= 0) {
        if (packet->stream_index == index) ++info.frames;
        av_packet_unref(packet);
    }
    av_packet_free(&packet);
    avformat_close_input(&format);
    return info;
}

struct Decoder {
    std::filesystem::path path;
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    SwsContext* sws = nullptr;
    AVPacket* packet = nullptr;
    AVFrame* frame = nullptr;
    int stream = -1;
    long decoded = 0;
    bool draining = false, done = false;

    ~Decoder() {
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

std::unique_ptr<Decoder> OpenDecoder(const std::filesystem::path& path) {
    auto decoder_state = std::make_unique<Decoder>();
    Decoder& s = *decoder_state;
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
    return decoder_state;
}

bool Next(Decoder& s, std::vector<std::uint8_t>& rgb) {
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

// Runs `f`, reporting what it throws in `outcome` instead: nothing crosses the boundary.
template <typename F>
auto Guarded(Outcome& outcome, F&& f) -> decltype(f()) {
    try {
        return f();
    } catch (const core::InputError& e) {
        outcome = {Outcome::kInput, e.what()};
    } catch (const std::exception& e) {
        outcome = {Outcome::kInternal, e.what()};
    }
    return decltype(f())();
}

const VideoBackend kBackend{
    [](const std::filesystem::path& path, int width, int height, const VideoSettings& settings,
       Outcome& outcome) -> void* {
        return Guarded(outcome, [&]() -> void* {
            return OpenEncoder(path, width, height, settings).release();
        });
    },
    [](void* encoder, const std::uint8_t* rgb, Outcome& outcome) {
        Guarded(outcome, [&] { AddFrame(*static_cast<Encoder*>(encoder), rgb); });
    },
    [](void* encoder, Outcome& outcome) {
        Guarded(outcome, [&] { Finish(*static_cast<Encoder*>(encoder)); });
    },
    [](const void* encoder) {
        return static_cast<int>(static_cast<const Encoder*>(encoder)->next_pts);
    },
    [](void* encoder) { delete static_cast<Encoder*>(encoder); },  // TempFile removes the file
    [](const std::filesystem::path& path, Outcome& outcome) -> void* {
        return Guarded(outcome, [&]() -> void* { return OpenDecoder(path).release(); });
    },
    [](const void* decoder) { return static_cast<const Decoder*>(decoder)->codec->width; },
    [](const void* decoder) { return static_cast<const Decoder*>(decoder)->codec->height; },
    [](void* decoder, std::vector<std::uint8_t>& rgb, Outcome& outcome) {
        return Guarded(outcome, [&] { return Next(*static_cast<Decoder*>(decoder), rgb); });
    },
    [](void* decoder) { delete static_cast<Decoder*>(decoder); },
    [](const std::filesystem::path& path, Outcome& outcome) {
        return Guarded(outcome, [&] { return Probe(path); });
    },
};

}  // namespace
}  // namespace mocapnav::render

extern "C" __attribute__((visibility("default"))) const mocapnav::render::VideoBackend*
mocapnav_video_backend() {
    return &mocapnav::render::kBackend;
}
