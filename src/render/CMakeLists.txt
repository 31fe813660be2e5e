mocapnav_module(render
    SOURCES embree_isa.cpp embree_device.cpp shapes.cpp render_world.cpp camera.cpp renderer.cpp packet_integrator.cpp lighting_cache.cpp denoiser.cpp material.cpp image.cpp
            video.cpp video_decoder.cpp mannequin.cpp scene_world.cpp sequence.cpp frame_annotations.cpp
    DEPS mocapnav::core mocapnav::mocap mocapnav::scene Eigen3::Eigen embree nlohmann_json::nlohmann_json
    PRIVATE_DEPS fmt::fmt TBB::tbb PkgConfig::OIIO PkgConfig::LIBAV)
