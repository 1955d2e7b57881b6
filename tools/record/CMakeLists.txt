# ifom_record, ifom_replay: a run's samples into one SQLite file and back onto a domain.
# Pure core (the file: schema, topics, info, pacing), thin DDS part (the recorder's
# readers, the replay's writers), small mains.
find_package(SQLite3 REQUIRED)

add_library(ifom_record_core STATIC core/src/recording.cpp)
target_include_directories(ifom_record_core PUBLIC core/include)
target_link_libraries(ifom_record_core PUBLIC SQLite::SQLite3 PRIVATE ifom_warnings)

add_library(ifom_record_bus STATIC node/record_bus.cpp)
target_include_directories(ifom_record_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ifom_record_bus PUBLIC ifom_record_core ifom_dds PRIVATE ifom_warnings)

add_executable(ifom_record record_main.cpp)
target_compile_definitions(ifom_record PRIVATE IFOM_QOS_PROFILES="${IFOM_QOS_PROFILES}")
target_link_libraries(ifom_record PRIVATE ifom_record_bus ifom_cli ifom_warnings)

add_executable(ifom_replay replay_main.cpp)
target_compile_definitions(ifom_replay PRIVATE IFOM_QOS_PROFILES="${IFOM_QOS_PROFILES}")
target_link_libraries(ifom_replay PRIVATE ifom_record_bus ifom_cli ifom_warnings)
