# soils/ suites (soildem_boost_test: the top-level CMakeLists.txt)
soildem_boost_test(TARGET test_matching NAME soils_matching SOURCE test_matching.cpp LIBS soildem_soils
                   DEFINES SOILDEM_SOILS_DIR="${CMAKE_SOURCE_DIR}/soils" LABEL soils TIMEOUT 60)
soildem_boost_test(TARGET test_sweep NAME soils_sweep SOURCE test_sweep.cpp LIBS soildem_soils LABEL soils TIMEOUT 300)
soildem_boost_test(TARGET test_diagnose NAME soils_diagnose SOURCE test_diagnose.cpp LIBS soildem_soils
                   LABEL soils TIMEOUT 900)
soildem_boost_test(TARGET test_compare NAME soils_compare SOURCE test_compare.cpp LIBS soildem_soils LABEL soils TIMEOUT 60)
soildem_boost_test(TARGET test_table1_rows NAME soils_table1_rows SOURCE test_table1_rows.cpp LIBS soildem_soils
                   DEFINES SOILDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" LABEL soils TIMEOUT 60)
# Kill anywhere, lose nothing: sweep and calibrate killed (SIGKILL) again and again and resumed, through the binary
soildem_boost_test(TARGET test_kill_resume NAME soils_kill_resume SOURCE test_kill_resume.cpp
                   LIBS nlohmann_json::nlohmann_json LABEL soils TIMEOUT 180 BINARY)
soildem_boost_test(TARGET test_recommend NAME soils_recommend SOURCE test_recommend.cpp LIBS soildem_soils
                   LABEL soils TIMEOUT 60)
# The claims ledger's rules on hand-made seeds (no simulation)
soildem_boost_test(TARGET test_claims NAME soils_claims SOURCE test_claims.cpp LIBS soildem_soils LABEL soils TIMEOUT 30)
# The naming rule of a diagnosis round, case by case (no simulation)
soildem_boost_test(TARGET test_naming_rule NAME soils_naming_rule SOURCE test_naming_rule.cpp LIBS soildem_soils
                   LABEL soils TIMEOUT 30)
# Morris elementary effects against closed forms (no simulation)
soildem_boost_test(TARGET test_morris NAME soils_morris SOURCE test_morris.cpp LIBS soildem_soils LABEL soils TIMEOUT 30)
# reproduce redoes every run unless --resume (one combination, one seed, both scenarios; ~30 s)
soildem_boost_test(TARGET test_reproduce NAME soils_reproduce SOURCE test_reproduce.cpp
                   LIBS nlohmann_json::nlohmann_json LABEL soils TIMEOUT 240 BINARY)
# Shards of one run journal started at once by GNU parallel (calibrate, sensitivity, diagnose; sweep on one folder):
# one process's outputs, each run made once, the merge's checks (~30 s; skipped without GNU parallel)
add_test(NAME soils_shards COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_shards.sh $<TARGET_FILE:soildem>)
set_tests_properties(soils_shards PROPERTIES LABELS soils TIMEOUT 120 SKIP_RETURN_CODE 77)
# What a diagnosis scores (out of reach, censored columns, baseline warnings) and the measurement it proposes (no
# simulation)
soildem_boost_test(TARGET test_diagnose_screen NAME soils_diagnose_screen SOURCE test_diagnose_screen.cpp LIBS soildem_soils
                   DEFINES SOILDEM_SOILS_DIR="${CMAKE_SOURCE_DIR}/soils" LABEL soils TIMEOUT 30)
