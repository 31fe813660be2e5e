#include "render/video.h"

#include <algorithm>
#include <cmath>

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

namespace mocapnav::render {

struct VideoEncoder::State {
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

    ~State() {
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

VideoEncoder::VideoEncoder(const std::filesystem::path& path, int width, int height,
                           const VideoSettings& settings)
    : state_(std::make_unique<State>()) {
    State& s = *state_;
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
    int ret = avformat_alloc_output_context2(&s.format, nullptr, container, s.temp->path().c_str());
    if (ret < 0) s.Fail(fmt::format("creating the {} container", container), ret);
    const AVCodec* encoder = nullptr;
    if (kind == VideoFormat::kMp4H264) {
        encoder = avcodec_find_encoder_by_name("libx264");
        if (!encoder) encoder = avcodec_find_encoder(AV_CODEC_ID_H264);
    } else {
        encoder = avcodec_find_encoder_by_name(kind == VideoFormat::kWebmVp9 ? "libvpx-vp9"
                                                                             : "libwebp_anim");
    }
    if (!encoder) {
        throw core::InputError({path.string()},
                               fmt::format("video: FFmpeg has no encoder for {}", container));
    }
    s.codec = avcodec_alloc_context3(encoder);
    s.codec->width = s.out_width;
    s.codec->height = s.out_height;
    s.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    const AVRational rate = av_d2q(settings.fps, 100000);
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
    if ((ret = avcodec_open2(s.codec, encoder, nullptr)) < 0)
        s.Fail(fmt::format("opening the {} encoder", encoder->name), ret);
    s.stream = avformat_new_stream(s.format, nullptr);
    s.stream->time_base = s.codec->time_base;
    s.stream->avg_frame_rate = rate;
    avcodec_parameters_from_context(s.stream->codecpar, s.codec);
    if ((ret = avio_open(&s.format->pb, s.temp->path().c_str(), AVIO_FLAG_WRITE)) < 0)
        s.Fail("opening the file", ret);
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
    // BT.709 limited range, as players assume for HD H.264 without colour tags.
    s.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, s.out_width, s.out_height,
                           AV_PIX_FMT_YUV420P, s.out_width < width ? SWS_AREA : SWS_BILINEAR,
                           nullptr, nullptr, nullptr);
    if (!s.sws)
        throw core::InputError({path.string()}, "video: cannot create the RGB to YUV converter");
    sws_setColorspaceDetails(s.sws, sws_getCoefficients(SWS_CS_ITU709), 1,
                             sws_getCoefficients(SWS_CS_ITU709), 0, 0, 1 << 16, 1 << 16);
}

VideoEncoder::~VideoEncoder() = default;  // the TempFile removes an unfinished file

void VideoEncoder::AddFrame(const std::uint8_t* rgb) {
    State& s = *state_;
    if (s.finished) throw core::InternalError("video: frame added after Finish()");
    int ret = av_frame_make_writable(s.frame);
    if (ret < 0) s.Fail("preparing a frame", ret);
    const std::uint8_t* src[1] = {rgb};
    const int stride[1] = {3 * s.width};
    sws_scale(s.sws, src, stride, 0, s.height, s.frame->data, s.frame->linesize);
    s.frame->pts = s.next_pts++;
    s.Encode(s.frame);
}

void VideoEncoder::Finish() {
    State& s = *state_;
    if (s.finished) return;
    s.Encode(nullptr);
    const int ret = av_write_trailer(s.format);
    if (ret < 0) s.Fail("writing the trailer", ret);
    avio_closep(&s.format->pb);
    s.temp->Commit();
    s.finished = true;
}

int VideoEncoder::frames() const { return static_cast<int>(state_->next_pts); }

VideoInfo ProbeVideo(const std::filesystem::path& path) {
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

}  // namespace mocapnav::render
