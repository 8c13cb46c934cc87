# The analytic hybrid simulations (src/hybrid) and their per-phase laws: the
# law (40) tracker, the HZD output law, ten steps against the Poincaré
# prediction. Own executable: it replaces the global operator new/delete.
fivelink_add_test(hybrid_tests SOURCES hybrid_sim_test.cc
                  LIBS fivelink_hybrid fivelink_gait fivelink_model)
