# ifom_validate: loads and validates a scenario and everything it names.
add_executable(ifom_validate ifom_validate.cpp)
target_link_libraries(ifom_validate PRIVATE ifom_core ifom_cli ifom_warnings)
