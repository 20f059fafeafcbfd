# voxsurf on a real Slurm (tests/farm/slurm_test.sh): a single-node cluster started by hand, a job
# array, SIGKILL / SIGTERM + requeue, mismatched arrays. Skipped (exit 77, shown by ctest as
# "Skipped" with the reason in its output) where Slurm cannot run: not root, slurm-wlm or munge
# not installed. Serial: it times how fast a cancelled task stops, and it starts daemons.
add_test(NAME farm.slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:voxsurf>
                 ${CMAKE_BINARY_DIR}/examples/booth ${CMAKE_BINARY_DIR}/test-tmp/farm.slurm)
set_tests_properties(farm.slurm PROPERTIES SKIP_RETURN_CODE 77 LABELS farm RUN_SERIAL TRUE TIMEOUT 300)
