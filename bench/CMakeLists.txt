# Benchmarks: timed runs of real cases (bench/*.toml) and Google Benchmark micro-benchmarks.
add_executable(uwblast_dem_bench dem_step_bench.cpp)
target_link_libraries(uwblast_dem_bench PRIVATE uwblast_dem benchmark::benchmark)
