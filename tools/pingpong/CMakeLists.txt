# ifom_pingpong: round-trip time of one lock-step DDS hop, and the delivery options
# measured side by side (docs/performance.md, "Delivery options").
# bench.idl: the experiment's own types, generated at build time without TypeObjects
# (no dynamic tool reads them).
set(BENCH_IDL ${CMAKE_CURRENT_SOURCE_DIR}/bench.idl)
set(BENCH_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/ifom/bench)
set(BENCH_GEN_SRCS ${BENCH_GEN_DIR}/bench.cxx ${BENCH_GEN_DIR}/benchPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${BENCH_GEN_SRCS} ${BENCH_GEN_DIR}/bench.h ${BENCH_GEN_DIR}/benchPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${BENCH_GEN_DIR}
  COMMAND ${FASTDDSGEN} -replace -d ${BENCH_GEN_DIR} ${BENCH_IDL} > ${BENCH_GEN_DIR}/fastddsgen.log
  DEPENDS ${BENCH_IDL}
  COMMENT "fastddsgen bench.idl"
  VERBATIM)
add_library(ifom_bench_idl STATIC ${BENCH_GEN_SRCS})
target_include_directories(ifom_bench_idl SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ifom_bench_idl PUBLIC fastcdr fastrtps)

add_executable(ifom_pingpong ifom_pingpong.cpp)
target_compile_definitions(ifom_pingpong PRIVATE IFOM_QOS_PROFILES="${IFOM_QOS_PROFILES}")
target_link_libraries(ifom_pingpong PRIVATE ifom_idl ifom_bench_idl ifom_cli fastrtps Threads::Threads
                                            ifom_warnings)
