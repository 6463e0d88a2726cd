# Fuzz targets (docs/robustness.md, "Fuzzing"). Each target is built as a replay driver that
# runs in ctest (the seed corpus plus deterministic mutations of each seed; part of the
# sanitizer build too) and, with CHORD_FUZZ=ON and clang, as a libFuzzer executable.
# Under the sanitizers a mutation costs about 25 ms against 2 in Release: fewer there, so the
# CI's sanitizer pass stays within its time (the Release pass replays all 200).
if(CHORD_SANITIZE)
  set(chord_fuzz_default_mutations 50)
else()
  set(chord_fuzz_default_mutations 200)
endif()
set(CHORD_FUZZ_MUTATIONS ${chord_fuzz_default_mutations} CACHE STRING
    "mutations of each seed in the fuzz replay tests")
file(GLOB_RECURSE CHORD_FUZZ_RUN_FILE_SEEDS CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/configs/*.yaml")
# The plastic-hinge models take ~60 ms each to build (Release): fewer mutations of those
# (configs/steel/ holds a plastic-hinge portal too).
set(CHORD_FUZZ_HINGE_SEEDS ${CHORD_FUZZ_RUN_FILE_SEEDS})
list(FILTER CHORD_FUZZ_HINGE_SEEDS INCLUDE REGEX "/(plastic_hinge|steel)/")
list(FILTER CHORD_FUZZ_RUN_FILE_SEEDS EXCLUDE REGEX "/(plastic_hinge|steel)/")
file(GLOB CHORD_FUZZ_GROUND_MOTION_SEEDS CONFIGURE_DEPENDS
     "${PROJECT_SOURCE_DIR}/configs/ground-motions/*.AT2"
     "${CMAKE_CURRENT_SOURCE_DIR}/ground-motion-seeds/*")
set(CHORD_FUZZ_SAVE "${CMAKE_CURRENT_BINARY_DIR}/findings")
file(MAKE_DIRECTORY "${CHORD_FUZZ_SAVE}")

foreach(target run_file ground_motion)
  set(source "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp")
  add_executable(chord_fuzz_replay_${target} ${source} replay_main.cpp)
  target_link_libraries(chord_fuzz_replay_${target} PRIVATE chord_app chord_warnings)
  target_compile_definitions(chord_fuzz_replay_${target} PRIVATE
    CHORD_FUZZ_RUN_FILE_NAME="${PROJECT_SOURCE_DIR}/configs/dynamic/fuzz-input.yaml")
  add_dependencies(chord_fuzz_replay_${target} chord)  # the built-in plugins
  if(CHORD_FUZZ)
    add_executable(chord_fuzz_${target} ${source})
    target_link_libraries(chord_fuzz_${target} PRIVATE chord_app chord_warnings)
    target_compile_definitions(chord_fuzz_${target} PRIVATE
      CHORD_FUZZ_RUN_FILE_NAME="${PROJECT_SOURCE_DIR}/configs/dynamic/fuzz-input.yaml")
    target_compile_options(chord_fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(chord_fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()

add_test(NAME fuzz.run_file_replay
         COMMAND chord_fuzz_replay_run_file --mutations ${CHORD_FUZZ_MUTATIONS}
                 --save ${CHORD_FUZZ_SAVE} ${CHORD_FUZZ_RUN_FILE_SEEDS})
add_test(NAME fuzz.run_file_replay_hinge
         COMMAND chord_fuzz_replay_run_file --mutations 3 --save ${CHORD_FUZZ_SAVE}
                 ${CHORD_FUZZ_HINGE_SEEDS})
add_test(NAME fuzz.ground_motion_replay
         COMMAND chord_fuzz_replay_ground_motion --mutations ${CHORD_FUZZ_MUTATIONS}
                 --save ${CHORD_FUZZ_SAVE} ${CHORD_FUZZ_GROUND_MOTION_SEEDS})
