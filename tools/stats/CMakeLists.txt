# ifom_stats: a table per topic of Fast DDS's statistics topics (run_scenario.sh
# --statistics). Pure core (the table), thin DDS part (the statistics readers and the
# endpoints' topics from discovery), small main.
add_library(ifom_stats_core STATIC core/src/stats_table.cpp)
target_include_directories(ifom_stats_core PUBLIC core/include)
target_link_libraries(ifom_stats_core PRIVATE ifom_csv ifom_warnings)

# The statistics types (fastdds_statistics.idl says why they are generated here).
set(STATS_IDL ${CMAKE_CURRENT_SOURCE_DIR}/fastdds_statistics.idl)
set(STATS_GEN ${CMAKE_CURRENT_BINARY_DIR}/generated/ifom/stats)
set(STATS_SRCS ${STATS_GEN}/fastdds_statistics.cxx ${STATS_GEN}/fastdds_statisticsPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${STATS_SRCS} ${STATS_GEN}/fastdds_statistics.h ${STATS_GEN}/fastdds_statisticsPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${STATS_GEN}
  COMMAND ${FASTDDSGEN} -replace -d ${STATS_GEN} ${STATS_IDL} > ${STATS_GEN}/fastddsgen.log
  DEPENDS ${STATS_IDL}
  COMMENT "fastddsgen fastdds_statistics.idl"
  VERBATIM)
add_library(ifom_stats_idl STATIC ${STATS_SRCS})
target_include_directories(ifom_stats_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ifom_stats_idl PUBLIC fastcdr fastrtps)

add_library(ifom_stats_bus STATIC node/stats_bus.cpp)
# Built alone, not in a unity file: its Readers hold types of its anonymous namespace,
# which GCC flags (-Wsubobject-linkage) in any file but the compiled one.
set_source_files_properties(node/stats_bus.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(ifom_stats_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ifom_stats_bus PUBLIC ifom_stats_core ifom_dds PRIVATE ifom_stats_idl
                                            ifom_warnings)

add_executable(ifom_stats main.cpp)
target_compile_definitions(ifom_stats PRIVATE IFOM_QOS_PROFILES="${IFOM_QOS_PROFILES}")
target_link_libraries(ifom_stats PRIVATE ifom_stats_bus ifom_cli ifom_warnings)
