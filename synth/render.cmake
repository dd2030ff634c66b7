# Embree renderer with ground truth (owner: render).
list(APPEND SYNTH_SRCS embree_scene.cc camera_rig.cc background_texture.cc shading.cc
     ground_truth.cc render_frame.cc render_clip.cc render_sequence.cc)
list(APPEND SYNTH_TESTS embree_scene_test.cc render_frame_test.cc render_sequence_test.cc)
list(APPEND SYNTH_BENCH render_bench.cc)
