# libFuzzer targets (clang only): cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DSPIRALDNC_FUZZ=ON
# scripts/fuzz builds and runs them for a bounded time.
foreach(target gcode_reader_fuzz mesh_loader_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE engine)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
