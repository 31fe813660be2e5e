#include "app/render_options.h"

#include "render/embree_isa.h"

namespace mocapnav::app {

void AddRenderOptions(CLI::App& cmd, RenderCli& o) {
    cmd.add_option("--camera", o.camera,
                   "side (the paper's view), follow, top, three-quarter or demo (a smoothed "
                   "three-quarter follow)");
    cmd.add_option("--size", o.size, "image size WxH (default: the scene's, else 1280x720)");
    cmd.add_option("--spp", o.spp, "camera samples a pixel (default: the scene's, else 4)");
    cmd.add_option("--frames", o.frames, "frames A:B to render (either may be empty)");
    cmd.add_option("--frame-step", o.frame_step, "render every N-th frame (video at fps / N)")
        ->check(CLI::PositiveNumber);
    cmd.add_flag("--variance", o.variance,
                 "also write frames/variance/*.exr, each pixel's standard error (for compare)");
    cmd.add_option("--format", o.format, "frame files: png (8-bit sRGB) or exr (linear half)");
    cmd.add_option("--body", o.body,
                   "the character: skinned (default: a closed body skinned to the skeleton) or "
                   "capsules (the mannequin of capsules and spheres)");
    cmd.add_option("--cutaway", o.cutaway,
                   "cut obstacles away where they hide the character: auto (where they hide "
                   "more than 15% of it; the default for the demo camera), on, or off (the "
                   "default for the others)");
    cmd.add_option("--color", o.color, "colour the body by behaviour (default) or by side");
    cmd.add_option("--soft-shadows", o.sun_angle_deg,
                   "sun's angular radius in degrees (default 1.5: soft shadows; 0: hard ones)");
    cmd.add_option("--render-mode", o.render_mode,
                   "cached (default: static lighting cached once, per frame only the rays that "
                   "can meet the character) or full (every ray against everything)");
    cmd.add_flag("--denoise", o.denoise,
                 "edge-aware denoising of the noisy pixels, guided by albedo, normal and depth "
                 "(for videos; not with --variance)");
    cmd.add_option("--render-seed", o.seed, "seed of the pixel sampling (default: the scene's)");
    cmd.add_option("--embree-isa", o.embree_isa,
                   "Embree kernels: sse4.2, avx, avx2, avx512 or auto (default: "
                   "MOCAPNAV_EMBREE_ISA, else auto, the best this CPU runs)");
    cmd.add_flag("--show-roadmap", o.show_roadmap, "draw the roadmap's edges on the floor");
    cmd.add_flag("--show-boxes", o.show_boxes, "draw the reduced model's five boxes as wireframes");
    cmd.add_flag("--no-frames", o.no_frames, "write no frame images (video and strobe only)");
    cmd.add_option("--overlay", o.overlays,
                   "draw on the frames and videos: timeline (behaviour bar), name, label, all "
                   "or none (comma-separated; default none)")
        ->delimiter(',');
    cmd.add_flag("--no-contact-sheets", o.no_contact_sheets,
                 "write no contact sheets of the transitions (transitions/*.png)");
}

scenario::RenderOptions RenderCli::Resolve(bool video, int strobe) const {
    scenario::RenderOptions r;
    if (!camera.empty()) r.camera = camera;
    if (!size.empty()) r.size = scenario::ParseImageSize(size);
    if (spp > 0) r.spp = spp;
    if (!frames.empty()) scenario::ParseFrameRange(frames, r.first, r.last);
    r.frame_step = frame_step;
    r.variance = variance;
    r.denoise = denoise;
    r.format = format;
    r.color = color;
    if (!body.empty()) r.body = body;
    r.cutaway = cutaway;
    if (seed >= 0) r.seed = static_cast<std::uint64_t>(seed);
    if (sun_angle_deg >= 0) r.sun_angle_deg = sun_angle_deg;
    if (!render_mode.empty()) r.render_mode = render_mode;
    if (!embree_isa.empty()) {
        render::ResolveIsa(embree_isa);  // refused before anything is planned or written
        r.embree_isa = embree_isa;
    }
    r.roadmap = show_roadmap;
    r.boxes = show_boxes;
    r.frames = !no_frames;
    r.contact_sheets = !no_contact_sheets;
    r.overlays = overlays;
    r.video = video;
    r.strobe = strobe;
    return r;
}

}  // namespace mocapnav::app
