# The fuzz targets, one per parser (docs/ARCHITECTURE.md, "Tests"). Each is a
# tests/fuzz/<name>_fuzz.cpp defining LLVMFuzzerTestOneInput, with its seed corpus in
# tests/fuzz/corpus/<name>/.
#  - In the sanitizer build (STARBENCH_BUILD_FUZZERS, preset "asan", clang) each becomes
#    the libFuzzer program fuzz/<name>_fuzz, run by installer/fuzz.sh; the target
#    fuzz_targets builds them all (and only the libraries they link).
#  - In every other build each becomes <name>_corpus.
#  Either way the ctest test fuzz_corpus_<name> (label unit) runs it once over every input
#  of its corpus (libFuzzer's -runs=0 does that), so the inputs of past findings fail the
#  suite if their defect comes back.
set(STARBENCH_FUZZ_DIR "${CMAKE_CURRENT_LIST_DIR}")
if(STARBENCH_BUILD_FUZZERS)
  set(STARBENCH_FUZZ_SUFFIX _fuzz)
  add_custom_target(fuzz_targets)
else()
  set(STARBENCH_FUZZ_SUFFIX _corpus)
endif()

function(starbench_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  set(sources "${STARBENCH_FUZZ_DIR}/${name}_fuzz.cpp" ${ARG_SOURCES})
  set(program ${name}${STARBENCH_FUZZ_SUFFIX})
  if(STARBENCH_BUILD_FUZZERS)
    add_executable(${program} ${sources})
    target_link_options(${program} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${program} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
    add_dependencies(fuzz_targets ${program})
    add_test(NAME fuzz_corpus_${name} COMMAND ${program} -runs=0 "${STARBENCH_FUZZ_DIR}/corpus/${name}")
  else()
    add_executable(${program} ${sources} "${STARBENCH_FUZZ_DIR}/corpus_main.cpp")
    add_test(NAME fuzz_corpus_${name} COMMAND ${program} "${STARBENCH_FUZZ_DIR}/corpus/${name}")
  endif()
  set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS unit TIMEOUT 300)
  target_link_libraries(${program} PRIVATE ${ARG_LIBS})
  target_include_directories(${program} PRIVATE "${STARBENCH_FUZZ_DIR}")
  starbench_compile_options(${program})
endfunction()

starbench_fuzz_target(profile_json LIBS hal_sim Qt6::Core)
# The bench configuration parser lives in the application; only its file is built here,
# so the fuzz build needs no ui.
starbench_fuzz_target(bench_json SOURCES "${PROJECT_SOURCE_DIR}/app/bench_config.cpp"
  LIBS core_json hal_sim hal_camera hal_modbus hal_telemetry Qt6::Core)
starbench_publish_headers(bench_json${STARBENCH_FUZZ_SUFFIX} app "${PROJECT_SOURCE_DIR}/app" PRIVATE)
starbench_fuzz_target(register_map_json LIBS hal_modbus)
starbench_fuzz_target(telemetry_description_json LIBS hal_telemetry)
starbench_fuzz_target(telemetry_stream LIBS hal_telemetry)
starbench_fuzz_target(plan_json LIBS core_plan)
starbench_fuzz_target(run_options_json LIBS core_run)
starbench_fuzz_target(fits LIBS core_imageio)
starbench_fuzz_target(png LIBS core_imageio)
starbench_fuzz_target(tiff LIBS core_imageio)
starbench_fuzz_target(pgm LIBS core_imageio)
starbench_fuzz_target(replay_sidecar LIBS hal_replay)
starbench_fuzz_target(sensor_request LIBS hal_remote hal_sim)
starbench_fuzz_target(sensor_reply LIBS hal_remote)
starbench_fuzz_target(modbus_reply LIBS hal_modbus)
starbench_fuzz_target(session_file LIBS core_session)
starbench_fuzz_target(star_layout LIBS core_campaign)
starbench_fuzz_target(unit_specification LIBS core_campaign)

# The writer of the seeds that come from StarBench's own writers (tests/fuzz/make_seeds.cpp), built on demand.
add_executable(make_seeds EXCLUDE_FROM_ALL "${STARBENCH_FUZZ_DIR}/make_seeds.cpp")
target_link_libraries(make_seeds PRIVATE core_session core_plan core_run)
starbench_compile_options(make_seeds)
