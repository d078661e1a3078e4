# Repose engine tests on a reduced case (cylinder 25 x 30 mm on a 65 mm base, ~120 spheres of 5 mm).
soildem_boost_test(TARGET test_repose NAME repose SOURCE test_repose.cpp LIBS soildem_repose LABEL repose TIMEOUT 600)

# Heap and packing measurements on constructed packings (a few seconds)
soildem_boost_test(TARGET test_measure NAME measure SOURCE test_measure.cpp LIBS soildem_repose LABEL repose TIMEOUT 60)

# The poured fill and the heap state on real runs (about 25 s)
soildem_boost_test(TARGET test_fill NAME fill SOURCE test_fill.cpp LIBS soildem_repose LABEL repose TIMEOUT 180)

# The HLS time step and the Walton-Braun loop at it (a second)
soildem_boost_test(TARGET test_time_step NAME time_step SOURCE test_time_step.cpp
                   LIBS soildem_repose soildem_verification LABEL repose TIMEOUT 60)

# When the final settle stops (a few seconds)
soildem_boost_test(TARGET test_settle NAME settle SOURCE test_settle.cpp LIBS soildem_repose LABEL repose TIMEOUT 60)

# Fuzzed inputs through the binary: every configuration field and contact flag, whole broken files (~25 s;
# SOILDEM_FUZZ_LONG=1 for every mutation)
soildem_boost_test(TARGET test_input_fuzz NAME input_fuzz SOURCE test_input_fuzz.cpp LIBS soildem_repose
                   LABEL repose TIMEOUT 120 BINARY)

# Impact speeds against free fall and closing speed, the design-speed check, the lattice fill's count (a few s)
soildem_boost_test(TARGET test_impacts NAME impacts SOURCE test_impacts.cpp LIBS soildem_repose LABEL repose TIMEOUT 60)

# The energy ledger: closed forms on tiny set-ups, its creation check, a reduced run with it on and off (~10 s)
soildem_boost_test(TARGET test_energy NAME energy SOURCE test_energy.cpp LIBS soildem_repose LABEL repose TIMEOUT 120)

# The contact-history stores against the plain merge they replaced (instant)
soildem_boost_test(TARGET test_history_store NAME history_store SOURCE test_history_store.cpp LIBS soildem_repose LABEL repose TIMEOUT 60)

# soildem against LAMMPS and LIGGGHTS on exported two-body decks: the exact mappings to 0.5 %, one rank and two
# (scripts/export/check_peers.py --quick, ~7 s each; skipped when Debian's lammps / liggghts is not installed)
foreach(engine lammps liggghts)
  add_test(NAME ${engine}_export COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/export/check_peers.py --quick --engine ${engine}
           --soildem $<TARGET_FILE:soildem> --out ${CMAKE_CURRENT_BINARY_DIR}/${engine}_export)
  set_tests_properties(${engine}_export PROPERTIES LABELS repose TIMEOUT 60 SKIP_RETURN_CODE 77)
endforeach()

# The neighbour search against the all-pairs search (instant)
soildem_boost_test(TARGET test_neighbour_list NAME neighbour_list SOURCE test_neighbour_list.cpp LIBS soildem_repose LABEL repose TIMEOUT 60)

# The vector pair loops against the scalar loop, bit for bit, on every vector-ready model (~30 s)
soildem_boost_test(TARGET test_pair_loop NAME pair_loop SOURCE test_pair_loop.cpp LIBS soildem_repose LABEL repose TIMEOUT 180)

# The pair-kernel objects: no inline function escaped with AVX encodings, no FMA (instant)
if(TARGET soildem_repose AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  add_test(NAME pair_kernel_objects COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_kernel_objects.py $<TARGET_FILE:soildem_repose>)
  set_tests_properties(pair_kernel_objects PROPERTIES LABELS repose TIMEOUT 60)
endif()
