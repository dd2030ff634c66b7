# solver: the paper's method (background, silhouette, 2D fit, 3D lift, key frames, outputs).
# The default 2D pose prior (solver/pose_prior.h), compiled in; CMake re-runs when it changes.
set(_prior_json "${PROJECT_SOURCE_DIR}/data/priors/pose_prior_2d.json")
file(READ "${_prior_json}" SILMOCAP_POSE_PRIOR_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_prior_json}")
configure_file(builtin_pose_prior.cc.in "${CMAKE_CURRENT_BINARY_DIR}/builtin_pose_prior.cc" @ONLY)

silmocap_add_library(silmocap_solver
  SRCS
    # 2D fit (Sec. 3.3, Algorithms 1-6)
    angle_search.cc
    contour_analysis.cc
    fit2d.cc
    fit2d_options.cc
    model_drawer.cc
    normalized_silhouette.cc
    similarity.cc
    # frames, background and silhouette (Sec. 3.2)
    background.cc
    background_options.cc
    frame_source.cc
    silhouette.cc
    silhouette_options.cc
    # several people: components, tracks, the performer
    blob_tracker.cc
    components.cc
    performer.cc
    tracked_solve.cc
    tracking_front_end.cc
    tracking_options.cc
    # 3D lift, key frames, the pipeline and its outputs (Sec. 3.4)
    interpolation.cc
    keyframes.cc
    lift3d.cc
    lift3d_options.cc
    library_versions.cc
    overlay.cc
    solve_pipeline.cc
    solver_options.cc
    solve_video.cc
    # the sequence solver (beyond the paper)
    chain_viterbi.cc
    depth_signs.cc
    edge_support.cc
    occlusion_evidence.cc
    orientation_inference.cc
    pose_prior.cc
    refine.cc
    ${CMAKE_CURRENT_BINARY_DIR}/builtin_pose_prior.cc
    sequence_options.cc
    sequence_solver.cc
    torso_width.cc
    track2d.cc
  DEPS silmocap_core
  PRIVATE_DEPS ${OpenCV_LIBS} nlohmann_json::nlohmann_json Ceres::ceres
)
silmocap_add_test(silmocap_solver_test
  SRCS
    angle_search_test.cc
    background_test.cc
    blob_tracker_test.cc
    contour_analysis_test.cc
    fit2d_test.cc
    frame_source_test.cc
    interpolation_test.cc
    keyframes_test.cc
    lift3d_test.cc
    performer_test.cc
    silhouette_test.cc
    solve_video_test.cc
    tracked_solve_test.cc
    similarity_test.cc
    pose_prior_test.cc
    chain_viterbi_test.cc
    depth_signs_test.cc
    track2d_test.cc
    refine_test.cc
    orientation_inference_test.cc
  DEPS silmocap_solver ${OpenCV_LIBS} nlohmann_json::nlohmann_json Ceres::ceres
)
silmocap_add_benchmark(silmocap_solver_bench
  SRCS fit2d_bench.cc refine_bench.cc segmentation_bench.cc sequence_bench.cc
  DEPS silmocap_solver ${OpenCV_LIBS}
)
