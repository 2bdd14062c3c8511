# Benchmarks: timed runs of real cases (bench/*.toml) and Google Benchmark micro-benchmarks.
