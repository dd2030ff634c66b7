# sequence (beyond the paper): the clip as a whole. 2D tracking, the chain Viterbi, the pose
# prior, orientation and sides, depth signs, and the 3D stage that lifts (and refines) every
# frame.
# The default 2D pose prior (pose_prior.h), compiled in; CMake re-runs when it changes.
set(_prior_json "${PROJECT_SOURCE_DIR}/data/priors/pose_prior_2d.json")
file(READ "${_prior_json}" SILMOCAP_POSE_PRIOR_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_prior_json}")
configure_file(builtin_pose_prior.cc.in "${CMAKE_CURRENT_BINARY_DIR}/builtin_pose_prior.cc" @ONLY)

silmocap_add_library(silmocap_sequence
  SRCS
    ${CMAKE_CURRENT_BINARY_DIR}/builtin_pose_prior.cc
    chain_viterbi.cc
    cue_pairing.cc
    depth_signs.cc
    edge_support.cc
    occlusion_evidence.cc
    orientation_inference.cc
    part_sides.cc
    pose_prior.cc
    sequence_options.cc
    sequence_solver.cc
    torso_width.cc
    track2d.cc
    track2d_arms.cc
    track2d_fresh.cc
    track2d_identities.cc
    track2d_unseen.cc
    tracked_fit.cc
  DEPS silmocap_core silmocap_fit2d silmocap_lift silmocap_refine silmocap_solver_evidence
  PRIVATE_DEPS nlohmann_json::nlohmann_json
)
silmocap_add_test(silmocap_sequence_test
  SRCS
    chain_viterbi_test.cc
    cue_pairing_test.cc
    depth_signs_test.cc
    orientation_inference_test.cc
    part_sides_test.cc
    pose_prior_test.cc
    sequence_solver_test.cc
    track2d_test.cc
  DEPS silmocap_sequence
)
