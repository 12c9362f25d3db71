# Benchmark programs (added with the benchmark).
