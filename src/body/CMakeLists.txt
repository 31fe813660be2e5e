# The character's skinned body: pieces sized by body part on any mapped humanoid skeleton,
# their smooth union meshed with VTK, skin weights, dual-quaternion skinning, and the checks of
# a posed body (closed, volume kept, no part inside another, none under the floor).
mocapnav_module(body
    SOURCES body_pieces.cpp body_mesh.cpp skin_weights.cpp skinned_body.cpp body_checks.cpp
    DEPS mocapnav::mocap mocapnav::core Eigen3::Eigen
    PRIVATE_DEPS ${VTK_LIBRARIES})
