# The cluster script, run against a stand-in sbatch.
add_test(NAME SlurmArray.ShardsMergeIntoOneReport
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE_DIR:mocapnav> ${CMAKE_BINARY_DIR}/test_tmp/slurm_array)
