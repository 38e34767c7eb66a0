# One test executable per room; every TEST becomes its own ctest entry.
include(GoogleTest)

function(auvsim_room_tests name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*_test.cc ${dir}/support/*.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    AUVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AUVSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS ${dir} DISCOVERY_TIMEOUT 60)
endfunction()

auvsim_room_tests(spec_tests spec auvsim_spec)
auvsim_room_tests(engine_tests engine auvsim_engine)
auvsim_room_tests(control_tests control auvsim_control)
auvsim_room_tests(render_tests render auvsim_render)
auvsim_room_tests(run_tests run auvsim_run)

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
if(TARGET run_tests)
  add_dependencies(run_tests auvsim)
endif()

# The committed meshes are exactly what the deterministic generator makes.
add_test(NAME assets/reproducible
  COMMAND sh -c "rm -rf '${PROJECT_BINARY_DIR}/assets_check' && mkdir -p '${PROJECT_BINARY_DIR}/assets_check' && '$<TARGET_FILE:generate_assets>' '${PROJECT_BINARY_DIR}/assets_check' && for f in '${PROJECT_BINARY_DIR}'/assets_check/*.obj; do cmp \"$f\" '${PROJECT_SOURCE_DIR}/assets/'\"$(basename $f)\" || exit 1; done")
set_tests_properties(assets/reproducible PROPERTIES LABELS assets)

# The repository stands alone: no file points at reference material outside it, and every
# docs/references.md anchor a file cites exists.
add_test(NAME docs/references
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_references.cmake)
set_tests_properties(docs/references PROPERTIES LABELS docs)
