# Frontend tests run without a device; the render tests render through the engine's render harness
# (tests/support/render_harness.hpp) and link no game library (tests/README.md).
add_executable(render_frontend_tests
  frame_planner_test.cpp
  plan_semantics_test.cpp
  frame_debugger_test.cpp
  culling_test.cpp
  light_volumes_test.cpp
  reflection_probes_test.cpp
  sky_ambient_test.cpp
  sort_key_test.cpp
  batching_test.cpp
  cpu_copies_test.cpp
  quality_tiers_test.cpp
  feature_settings_test.cpp
  forward_lights_test.cpp
  extract_test.cpp
  depth_views_test.cpp
  shadow_cascades_test.cpp
  shadow_views_test.cpp
  shadow_plan_test.cpp)
target_link_libraries(render_frontend_tests PRIVATE engine_render GTest::gtest_main)
gtest_discover_tests(render_frontend_tests DISCOVERY_MODE PRE_TEST)

# validate_plan (frontend only, no device): every plan of the built-in scenes passes, each bad
# index is refused by name.
add_executable(validate_plan_tests validate_plan_test.cpp)
target_link_libraries(validate_plan_tests PRIVATE engine_test_scenes engine_render GTest::gtest_main)
gtest_discover_tests(validate_plan_tests DISCOVERY_MODE PRE_TEST)

# The seed's scenes against the tutorial's draw-call table (frontend only, no device).
add_executable(seed_scene_tests seed_scene_test.cpp)
target_link_libraries(seed_scene_tests PRIVATE engine_test_scenes engine_render GTest::gtest_main)
gtest_discover_tests(seed_scene_tests DISCOVERY_MODE PRE_TEST)

if(NOT ENGINE_BUILD_DEVICE_TESTS)
  return()
endif()

# The demo scene's forward goldens, batching and MSAA against the plain image, cached shadow maps and
# probe captures over frames.
add_executable(demo_render_tests demo_render_test.cpp)
target_link_libraries(demo_render_tests PRIVATE engine_render_harness engine_test_support GTest::gtest_main)
gtest_discover_tests(demo_render_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# The deferred path against the forward path, its light-volume stencil, debug views and goldens.
add_executable(deferred_render_tests deferred_render_test.cpp)
target_link_libraries(deferred_render_tests
  PRIVATE engine_render_harness engine_vulkan engine_scene engine_test_support GTest::gtest_main)
gtest_discover_tests(deferred_render_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")
# The golden scenes under each device profile (issue 27, engine/vulkan/device_profile.hpp): the
# same images within the goldens' own tolerance. Five scenes, both paths, LDR and HDR (20 goldens
# a profile); tests/game's device_profile_applied_* check that each profile takes effect.
file(GLOB device_profiles CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/device_profiles/*.json)
set(profile_goldens "EveryScene/SceneGolden.MatchesGolden/demo_*:EveryScene/SceneGolden.MatchesGolden/shadows_*")
string(APPEND profile_goldens ":EveryScene/SceneGolden.MatchesGolden/reflections_*_*:EveryScene/SceneGolden.MatchesGolden/spotlights_*")
string(APPEND profile_goldens ":EveryScene/SceneGolden.MatchesGolden/peer_*")
foreach(profile IN LISTS device_profiles)
  get_filename_component(profile_name ${profile} NAME_WE)
  add_test(NAME device_profile_goldens_${profile_name}
           COMMAND deferred_render_tests --gtest_filter=${profile_goldens})
  set_tests_properties(device_profile_goldens_${profile_name} PROPERTIES LABELS "render"
                       ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT};ENGINE_DEVICE_PROFILE=${profile}")
endforeach()

# Shadows as geometry: where a caster's shadow must land, for each light kind, in both paths.
add_executable(shadow_render_tests shadow_render_test.cpp)
target_link_libraries(shadow_render_tests
  PRIVATE engine_render engine_vulkan engine_scene engine_test_support GTest::gtest_main)
gtest_discover_tests(shadow_render_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# Reflection probes as geometry: a box-projected mirror room, and the prefilter's mean.
add_executable(probe_render_tests probe_render_test.cpp)
target_link_libraries(probe_render_tests
  PRIVATE engine_render engine_vulkan engine_scene engine_test_support GTest::gtest_main)
gtest_discover_tests(probe_render_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# Hostile scenes (100,000 lights, no objects, overflowing, zero-scale and mirrored transforms,
# degenerate cameras, a million triangles, a 16384-square texture, a 10,000-deep node chain): a
# clean image or a clear error, never a crash or a hang.
add_executable(hostile_scene_tests hostile_scene_test.cpp)
target_link_libraries(hostile_scene_tests PRIVATE engine_render_harness engine_test_support nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(hostile_scene_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}" TIMEOUT 600)

add_executable(ambient_occlusion_tests ambient_occlusion_test.cpp)
target_link_libraries(ambient_occlusion_tests PRIVATE engine_render_harness engine_test_support GTest::gtest_main)
gtest_discover_tests(ambient_occlusion_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

# The shared models rendered as the demo renders a scene file; Draco files against their originals.
add_executable(model_render_tests model_render_test.cpp)
target_link_libraries(model_render_tests PRIVATE engine_render_harness engine_test_support GTest::gtest_main)
gtest_discover_tests(model_render_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")

add_executable(decals_tests decals_test.cpp)
target_link_libraries(decals_tests PRIVATE engine_render_harness engine_test_support GTest::gtest_main)
gtest_discover_tests(decals_tests DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "render" ENVIRONMENT "${ENGINE_RENDER_TEST_ENVIRONMENT}")
