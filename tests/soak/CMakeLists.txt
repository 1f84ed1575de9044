# The live soak (soak.py): `versor run --headless --audio none` without a patch (the default piece, what a
# performer gets first) for 60 s under a steady OSC stream of 1,000 messages a second and a hot reload of
# its copy every 15 s: every message accounted for, no block past its deadline (0.2 % of the blocks
# allowed on a machine shared with other real-time threads; none with VERSOR_LIVE_STRICT=1), resident
# memory flat after the warm-up (label soak). The 10-minute runs, with --audio none and on a dummy JACK
# server, are run by hand (docs/osc.md, Soak).
if(NOT TARGET versor_osc)
  return()
endif()
find_program(VERSOR_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(VERSOR_SYSTEM_PYTHON)
  add_test(NAME soak.live_60s COMMAND ${VERSOR_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/soak.py $<TARGET_FILE:versor>
    default 60 --reload-every 15 --warmup 15 --allow-misses 0.002 --work ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(soak.live_60s PROPERTIES TIMEOUT 150 LABELS soak)
endif()
