# Benchmarks (not tests): each prints a Markdown table with the command, machine and date;
# results are kept in docs/benchmarks.md.
function(sfrc_add_bench name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE sfrc_warnings ${ARGN})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()
sfrc_add_bench(bench_fibres sfrc::micro)
sfrc_add_bench(bench_voxelise sfrc::micro)
sfrc_add_bench(bench_pack sfrc::pack)
sfrc_add_bench(bench_fft sfrc::fft sfrc::micro OpenMP::OpenMP_CXX)
sfrc_add_bench(bench_fft_rev sfrc::fft sfrc::micro)
sfrc_add_bench(bench_dem sfrc::dem sfrc::pack OpenMP::OpenMP_CXX Eigen3::Eigen)
