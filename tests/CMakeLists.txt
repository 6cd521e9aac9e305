include(GoogleTest)

file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(bumplab_tests ${TEST_SOURCES} test_support.cpp golden.cpp)
target_link_libraries(bumplab_tests PRIVATE bumplab_runner GTest::gtest_main)
target_compile_definitions(bumplab_tests PRIVATE BUMPLAB_BINARY="$<TARGET_FILE:bumplab>")
add_dependencies(bumplab_tests bumplab)
# Tests that need GL make a headless OSMesa context; none needs a display.
set(TEST_ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0"
                     "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
gtest_discover_tests(bumplab_tests DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600 ENVIRONMENT "${TEST_ENVIRONMENT}")

# The window path, for real, under a virtual X server.
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME window_runs_frames_under_xvfb
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:bumplab> run --frames 10 --size 640x360)
# Simulated presenter keys: next step, then the three terms off and the frames and arrows on.
add_test(NAME window_keys_toggle_terms_under_xvfb
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:bumplab> run --lesson ${CMAKE_CURRENT_SOURCE_DIR}/data/window_keys.toml
                 --frames 8 --size 640x360 --keys Right,A,D,S,T,V,W --print-state)
set_tests_properties(window_keys_toggle_terms_under_xvfb PROPERTIES PASS_REGULAR_EXPRESSION
  "\"step\": 2, \"method\": \"phong\", \"ambient\": true, \"diffuse\": false, \"specular\": true, \"frames\": true, \"vectors\": true, \"wireframe\": true")
# A lesson whose first step is a picture (a chart), then a scene: both paths of the window.
add_test(NAME window_shows_chart_steps_under_xvfb
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:bumplab> run --lesson ${CMAKE_SOURCE_DIR}/lessons/13-measured.toml
                 --frames 6 --size 640x360 --keys Right --print-state)
set_tests_properties(window_shows_chart_steps_under_xvfb PROPERTIES PASS_REGULAR_EXPRESSION "\"step\": 2, \"method\": \"pom\"")
# An old driver (Mesa told to offer only OpenGL 3.0): one line naming what it offers.
add_test(NAME window_on_an_old_driver_names_what_it_offers_under_xvfb
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" $<TARGET_FILE:bumplab> run --frames 2 --size 320x180)
set_tests_properties(window_on_an_old_driver_names_what_it_offers_under_xvfb PROPERTIES PASS_REGULAR_EXPRESSION
  "could not open an OpenGL 3.3 core window .*the driver offers OpenGL 3\\.0 .*bumplab needs OpenGL 3\\.3 core")
add_test(NAME no_display_says_so_in_one_line
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY $<TARGET_FILE:bumplab> run)
set_tests_properties(no_display_says_so_in_one_line PROPERTIES
  PASS_REGULAR_EXPRESSION "no display.*bumplab render")
set_tests_properties(no_display_says_so_in_one_line PROPERTIES ENVIRONMENT "${TEST_ENVIRONMENT}")
# Under Xvfb, Mesa's GLX driver is dlclose'd before LeakSanitizer looks, which leaves its
# allocations without symbols to suppress by; leaks are checked by every other test.
set_tests_properties(window_runs_frames_under_xvfb window_keys_toggle_terms_under_xvfb window_shows_chart_steps_under_xvfb PROPERTIES ENVIRONMENT "${TEST_ENVIRONMENT};ASAN_OPTIONS=detect_leaks=0")
set_tests_properties(window_on_an_old_driver_names_what_it_offers_under_xvfb PROPERTIES ENVIRONMENT
  "${TEST_ENVIRONMENT};ASAN_OPTIONS=detect_leaks=0;MESA_GL_VERSION_OVERRIDE=3.0")

# Benchmarks are programs, not tests: run build/bumplab_bench by hand.
add_executable(bumplab_bench benchmarks.cpp)
target_link_libraries(bumplab_bench PRIVATE bumplab_core benchmark::benchmark)
