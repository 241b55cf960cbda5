add_executable(bench_seven_span seven_span_bench.cpp)
target_link_libraries(bench_seven_span PRIVATE writcl benchmark::benchmark)
target_compile_definitions(bench_seven_span PRIVATE
  WRISEES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(bench_contact_kernel contact_kernel_bench.cpp)
target_include_directories(bench_contact_kernel PRIVATE ${CMAKE_SOURCE_DIR}/elements/wri)
target_link_libraries(bench_contact_kernel PRIVATE wricore benchmark::benchmark)
