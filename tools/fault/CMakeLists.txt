# ifom_fault: the launcher's notice that a process of the run died (docs/design.md, "Faults").
add_executable(ifom_fault ifom_fault.cpp)
target_compile_definitions(ifom_fault PRIVATE IFOM_QOS_PROFILES="${IFOM_QOS_PROFILES}")
target_link_libraries(ifom_fault PRIVATE ifom_dds ifom_cli ifom_warnings)
