# fuzz/: one libFuzzer target per parser (fuzz_<name>.cpp), their seeds and dictionaries, and the
# regression corpus of inputs that once crashed. `tools/fuzz.sh` builds and runs the fuzzers
# (clang, HALLWAY_FUZZ=ON); every build replays seeds/ and regressions/ through CTest.
set(HALLWAY_FUZZ_TARGETS scenario world map_server carmen_log relations keyframes ros_bag)

foreach(name IN LISTS HALLWAY_FUZZ_TARGETS)
  add_executable(fuzz_${name}_replay fuzz_${name}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${name}_replay PRIVATE hallway::harness)
  target_compile_definitions(fuzz_${name}_replay PRIVATE HALLWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  hallway_warnings(fuzz_${name}_replay)
  add_test(NAME fuzz_regression_${name}
           COMMAND fuzz_${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  # TIMEOUT: a regression that hangs again (e.g. the alias walk) fails in minutes, not at CI's limit.
  set_tests_properties(fuzz_regression_${name} PROPERTIES LABELS unit TIMEOUT 300)

  if(HALLWAY_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE hallway::harness)
    target_compile_definitions(fuzz_${name} PRIVATE HALLWAY_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
