# Shared DDS plumbing: participant from the XML profiles (and its DDS Security identity),
# typed readers/writers, the lock-step inboxes and waits, participant status and events,
# node options.
add_library(ifom_dds STATIC
  src/domain_lock.cpp
  src/fleet_states.cpp
  src/journal.cpp
  src/lockstep.cpp
  src/node_main.cpp
  src/node_options.cpp
  src/participant.cpp
  src/process_faults.cpp
  src/recorder_gate.cpp
  src/run_reporter.cpp
  src/security.cpp)
target_include_directories(ifom_dds PUBLIC include)
target_link_libraries(ifom_dds PUBLIC ifom_core ifom_cli ifom_tap ifom_idl fastrtps fastcdr Threads::Threads
                               PRIVATE ifom_warnings)
target_compile_definitions(ifom_dds PRIVATE IFOM_DEFAULT_QOS_FILE="${IFOM_QOS_PROFILES}")
