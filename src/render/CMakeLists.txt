mocapnav_module(render
    SOURCES embree_isa.cpp embree_device.cpp shapes.cpp render_world.cpp camera.cpp renderer.cpp packet_integrator.cpp lighting_cache.cpp denoiser.cpp material.cpp image.cpp
            video.cpp video_decoder.cpp mannequin.cpp character_view.cpp cutaway.cpp scene_world.cpp sequence.cpp frame_annotations.cpp
    DEPS mocapnav::core mocapnav::mocap mocapnav::scene Eigen3::Eigen embree nlohmann_json::nlohmann_json
    PRIVATE_DEPS fmt::fmt TBB::tbb)
# OpenImageIO (261 shared libraries, half a second before main) and FFmpeg's libraries (136)
# are loaded on first use, from plugins (core/plugin.h), not at every start. The libav one
# carries its own copy of core's errors and atomic files, and reports failures across the
# boundary as values, never as exceptions (render/video_backend.h).
mocapnav_plugin(oiio SOURCES oiio_plugin.cpp DEPS PkgConfig::OIIO)
mocapnav_plugin(libav
    SOURCES libav_plugin.cpp ${CMAKE_SOURCE_DIR}/src/core/error.cpp
            ${CMAKE_SOURCE_DIR}/src/core/atomic_file.cpp
    DEPS PkgConfig::LIBAV fmt::fmt)
add_dependencies(mocapnav_render mocapnav_plugin_oiio mocapnav_plugin_libav)
