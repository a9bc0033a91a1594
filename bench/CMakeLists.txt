# Benchmarks: Google Benchmark executables, run by hand (never pass/fail timings in unit tests).
find_package(benchmark REQUIRED)

# pdk_benchmark(<name> <sources...>): a benchmark executable in build/bin.
function(pdk_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE PDK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

if(TARGET pdk_capture_virtual_core)
  pdk_benchmark(bench_frame_generation frame_generation_bench.cpp)
  target_link_libraries(bench_frame_generation PRIVATE pdk_capture_virtual_core)
endif()
