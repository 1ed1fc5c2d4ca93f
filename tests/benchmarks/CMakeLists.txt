# Benchmarks are built with the tests but never run as tests: `build/tests/benchmarks/bench_statics`.
find_package(benchmark REQUIRED)
function(ankle_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ankle_app benchmark::benchmark)
endfunction()
ankle_benchmark(bench_statics bench_statics.cpp)
ankle_benchmark(bench_statics_3d bench_statics_3d.cpp)
target_compile_definitions(bench_statics_3d PRIVATE ANKLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
