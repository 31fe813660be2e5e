mocapnav_module(report
    SOURCES process.cpp figure.cpp vtk_export.cpp reproduction_report.cpp report_markup.cpp
            scenario_section.cpp batch_summary.cpp report_pass.cpp
    DEPS mocapnav::core Eigen3::Eigen nlohmann_json::nlohmann_json
    PRIVATE_DEPS fmt::fmt ${VTK_LIBRARIES})
