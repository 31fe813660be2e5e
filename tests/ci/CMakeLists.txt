# The cluster script, run against a stand-in sbatch.
add_test(NAME SlurmArray.ShardsMergeIntoOneReport
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh ${CMAKE_SOURCE_DIR}
                 $<TARGET_FILE_DIR:mocapnav> ${CMAKE_BINARY_DIR}/test_tmp/slurm_array)

# The layout's rule: #include between modules points down the pipeline (tools/check_layers.py).
add_test(NAME Layout.IncludesPointDownThePipeline
         COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/check_layers.py ${CMAKE_SOURCE_DIR}/src)
# And functions stay short: none over 80 lines, at most 10 over 60 (tools/function_lengths.py).
add_test(NAME Layout.FunctionsAreShort
         COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/function_lengths.py --top 0 --max 80 --few 10:60
                 ${CMAKE_SOURCE_DIR}/src)
