# vs-bench: the benchmarks quoted in docs/benchmarks.md (never timed tests: the machines are shared).
add_executable(vs-bench vs_bench.cpp)
target_link_libraries(vs-bench PRIVATE vservo::host vservo::sim vservo::sim_planar vservo::points vservo::app vservo::link opencv_imgproc)
vservo_warnings(vs-bench)
# The benchmark tool itself must keep working: a quick run whose every line is a JSON object.
add_test(NAME vs_bench_runs_and_prints_json_lines
  COMMAND ${Python3_EXECUTABLE} -c "import json,subprocess,sys; out=subprocess.run([sys.argv[1],'--quick'],check=True,capture_output=True,text=True).stdout.splitlines(); rows=[json.loads(l) for l in out]; assert len(rows)>=17, len(rows); assert all({'name','median','unit'}<=set(r) and r['median']>0 for r in rows)" $<TARGET_FILE:vs-bench>)
set_tests_properties(vs_bench_runs_and_prints_json_lines PROPERTIES LABELS bench)

# vs-track-bench: the edge tracker on the synthetic box sequence (docs/benchmarks.md, last section).
add_executable(vs-track-bench vs_track_bench.cpp)
target_link_libraries(vs-track-bench PRIVATE vservo::tracker vservo::sim_scene opencv_calib3d)
vservo_warnings(vs-track-bench)
add_test(NAME vs_track_bench_runs_and_prints_json_lines
  COMMAND ${Python3_EXECUTABLE} -c "import json,subprocess,sys; out=subprocess.run([sys.argv[1],'--quick'],check=True,capture_output=True,text=True).stdout.splitlines(); rows=[json.loads(l) for l in out]; assert len(rows)==10, len(rows); assert all({'name','median','unit'}<=set(r) for r in rows)" $<TARGET_FILE:vs-track-bench>)
set_tests_properties(vs_track_bench_runs_and_prints_json_lines PROPERTIES LABELS bench)

# vs-arm-bench: the simulated arm (docs/benchmarks.md, "The simulated arm").
add_executable(vs-arm-bench vs_arm_bench.cpp)
target_link_libraries(vs-arm-bench PRIVATE vservo::hal_simulated_arm)
vservo_warnings(vs-arm-bench)
add_test(NAME vs_arm_bench_runs_and_prints_json_lines
  COMMAND ${Python3_EXECUTABLE} -c "import json,subprocess,sys; out=subprocess.run([sys.argv[1],'--quick'],check=True,capture_output=True,text=True).stdout.splitlines(); rows=[json.loads(l) for l in out]; assert len(rows)==3, len(rows); assert all({'name','median','unit'}<=set(r) and r['median']>0 for r in rows)" $<TARGET_FILE:vs-arm-bench>)
set_tests_properties(vs_arm_bench_runs_and_prints_json_lines PROPERTIES LABELS bench)
