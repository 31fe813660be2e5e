mocapnav_module(report
    SOURCES process.cpp figure.cpp vtk_export.cpp
    DEPS mocapnav::core Eigen3::Eigen
    PRIVATE_DEPS fmt::fmt ${VTK_LIBRARIES})
