# Verification suites: each compares the two-body driver (or a law driven directly) with a closed form
# (../closed_forms.hpp), a peer code's run (peer-runs/) or published data (reference-data/), at a stated
# tolerance. One executable per suite.
set(SOILDEM_VERIFICATION_SUITES
  hertz_elastic
  normal_damping
  cohesion
  liquid_bridge
  oblique_impact
  rolling
  peer_runs
  registry
  mindlin
  plastic_adhesion
  jkr
  parallel_bond
  lessons)

foreach(suite ${SOILDEM_VERIFICATION_SUITES})
  soildem_boost_test(TARGET verify_${suite} NAME verify_${suite} SOURCE test_${suite}.cpp LIBS soildem_verification
    DEFINES SOILDEM_PEER_RUNS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/peer-runs"
            SOILDEM_REFERENCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference-data"
    LABEL verification TIMEOUT 120)
endforeach()

# The lessons (verification/lessons/): their suite reads the lessons' Markdown, the committed study's runs and the
# heap measurement; lesson_data writes the series of the figures no `soildem` command draws
# (scripts/make_lesson_figures.sh).
target_link_libraries(verify_lessons PRIVATE soildem_repose nlohmann_json::nlohmann_json)
target_compile_definitions(verify_lessons PRIVATE SOILDEM_LESSONS_DIR="${PROJECT_SOURCE_DIR}/verification/lessons"
  SOILDEM_PAPER_DIR="${PROJECT_SOURCE_DIR}/paper")
add_executable(lesson_data ../lessons/lesson_data.cpp)
target_link_libraries(lesson_data PRIVATE soildem_verification)
