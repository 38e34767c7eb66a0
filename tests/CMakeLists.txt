# The test tree mirrors the rooms: one test executable per room (the spec gets its own, as its
# library stands alone); every TEST becomes its own ctest entry, labelled by its folder.
include(GoogleTest)

# Helpers shared by several rooms' tests (a synthetic run folder and its world; the auvsim binary
# driven as a user runs it).
file(GLOB support_sources CONFIGURE_DEPENDS support/*.cc)
add_library(auvsim_test_support STATIC ${support_sources})
target_link_libraries(auvsim_test_support PUBLIC auvsim_engine GTest::gtest)
target_include_directories(auvsim_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(auvsim_test_support PRIVATE
  AUVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AUVSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")

function(auvsim_room_tests name)
  cmake_parse_arguments(ARG "" "" "DIRS;LINK" ${ARGN})
  set(sources "")
  foreach(dir IN LISTS ARG_DIRS)
    file(GLOB found CONFIGURE_DEPENDS ${dir}/*_test.cc ${dir}/support/*.cc)
    list(APPEND sources ${found})
  endforeach()
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    AUVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AUVSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS ${name} DISCOVERY_TIMEOUT 60)
endfunction()

auvsim_room_tests(spec_tests DIRS engine/spec LINK auvsim_spec)
auvsim_room_tests(engine_tests
  DIRS engine/plant engine/geometry engine/world engine/collision engine/record engine/sim
  LINK auvsim_engine auvsim_test_support)
auvsim_room_tests(control_tests
  DIRS control/gp control/gp_mpc control/linalg control/models control/mpc control/obstacles
       control/planning control/qp
  LINK auvsim_control auvsim_test_support)
auvsim_room_tests(render_tests DIRS render LINK auvsim_render auvsim_test_support)
auvsim_room_tests(sweep_tests DIRS sweep LINK auvsim_sweep)
auvsim_room_tests(app_tests DIRS app LINK auvsim_app auvsim_test_support)

# Every shipped world runs headless; any unmet expectation (collision, goal, error bound) fails.
file(GLOB_RECURSE world_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/worlds/*.yaml)
foreach(world IN LISTS world_files)
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR}/worlds ${world})
  if(rel MATCHES "(^|/)(base|include)/" OR rel MATCHES "\\.base\\.yaml$")
    continue()  # fragments meant to be included, not run
  endif()
  string(REGEX REPLACE "\\.yaml$" "" id ${rel})
  add_test(NAME world/${id}
    COMMAND auvsim run ${world} --out ${PROJECT_BINARY_DIR}/world_runs/${id} --no-render --quiet)
  set_tests_properties(world/${id} PROPERTIES LABELS worlds TIMEOUT 900)
endforeach()

# The end-to-end tests drive the auvsim binary.
if(TARGET app_tests)
  add_dependencies(app_tests auvsim)
endif()

# The committed meshes are exactly what the deterministic generator makes.
add_test(NAME assets/reproducible
  COMMAND sh -c "rm -rf '${PROJECT_BINARY_DIR}/assets_check' && mkdir -p '${PROJECT_BINARY_DIR}/assets_check' && '$<TARGET_FILE:generate_assets>' '${PROJECT_BINARY_DIR}/assets_check' && for f in '${PROJECT_BINARY_DIR}'/assets_check/*.obj; do cmp \"$f\" '${PROJECT_SOURCE_DIR}/assets/'\"$(basename $f)\" || exit 1; done")
set_tests_properties(assets/reproducible PROPERTIES LABELS assets)

# No include runs back up the layers drawn in ARCHITECTURE.md.
add_test(NAME layers/includes COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layers/includes PROPERTIES LABELS layers)

# The repository stands alone: no file points at reference material outside it, and every
# docs/references.md anchor a file cites exists.
add_test(NAME docs/references
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_references.cmake)
set_tests_properties(docs/references PROPERTIES LABELS docs)

# Pages are checked in a real browser (tests/support/check_page.py, headless Chromium): the
# checker itself must catch each fault it claims to, and a run's report.html must show (one
# page load each, a few seconds).
add_test(NAME browser/check_page_catches_faults
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/support/check_page_selftest.py)
set_tests_properties(browser/check_page_catches_faults PROPERTIES LABELS browser TIMEOUT 120)
add_test(NAME browser/run_report_page
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/app/report_page_in_browser.py $<TARGET_FILE:auvsim>
          ${PROJECT_SOURCE_DIR}/worlds/default.yaml ${PROJECT_BINARY_DIR}/browser/run_report)
set_tests_properties(browser/run_report_page PROPERTIES LABELS browser TIMEOUT 300)
# The Slurm executor on a localhost cluster (scripts/slurm-local.sh, started by the fixture;
# idempotent, so a cluster scripts/test.sh already brought up is reused).
set(auvsim_slurm_conf "SLURM_CONF=$ENV{AUVSIM_SLURM_DIR}/slurm.conf")
if(NOT DEFINED ENV{AUVSIM_SLURM_DIR})
  set(auvsim_slurm_conf "SLURM_CONF=/tmp/auvsim-slurm/slurm.conf")
endif()
add_test(NAME slurm/up COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-local.sh up)
set_tests_properties(slurm/up PROPERTIES LABELS slurm FIXTURES_SETUP slurm TIMEOUT 120)
add_test(NAME slurm/sweep_executor
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/app/sweep_slurm_test.py $<TARGET_FILE:auvsim>)
set_tests_properties(slurm/sweep_executor PROPERTIES LABELS slurm FIXTURES_REQUIRED slurm
  ENVIRONMENT "${auvsim_slurm_conf}" TIMEOUT 600)

# A soak of the closed loop: 20 random worlds of bench/soak_random_worlds.yaml (the 200-run
# version is a benchmark script) end complete or failed with a reason, never crashed or hung.
add_test(NAME sweep/soak_random_worlds
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/app/soak_sweep_test.py $<TARGET_FILE:auvsim>)
set_tests_properties(sweep/soak_random_worlds PROPERTIES LABELS soak TIMEOUT 900)


# The Python API (python/): pytest under tests/python and the examples under examples/python,
# with the module this build made. ctest passes only on exit 0, so pytest's exit 5 ("no tests
# collected") fails, and tests/python/conftest.py fails a session that ran fewer tests than it
# knows exist.
if(TARGET _auvsim)
  add_test(NAME python/pytest
    COMMAND ${AUVSIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider --strict-markers
            ${PROJECT_SOURCE_DIR}/tests/python)
  file(GLOB python_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
  set(python_tests python/pytest)
  foreach(example IN LISTS python_examples)
    get_filename_component(name ${example} NAME_WE)
    add_test(NAME python/example/${name}
      COMMAND ${AUVSIM_PYTHON_EXECUTABLE} ${example} --out ${PROJECT_BINARY_DIR}/python_examples/${name})
    list(APPEND python_tests python/example/${name})
  endforeach()
  set_tests_properties(${python_tests} PROPERTIES
    LABELS python TIMEOUT 900 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    ENVIRONMENT "PYTHONPATH=${AUVSIM_PYTHON_DIR};AUVSIM_BINARY_DIR=${PROJECT_BINARY_DIR};AUVSIM_CLI=$<TARGET_FILE:auvsim>")
  add_dependencies(_auvsim auvsim)
endif()
