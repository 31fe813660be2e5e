mocapnav_module(scene
    SOURCES scene.cpp scene_file.cpp mesh_loader.cpp floor_grid.cpp
    DEPS mocapnav::core Eigen3::Eigen
    PRIVATE_DEPS ${VTK_LIBRARIES} fmt::fmt)
