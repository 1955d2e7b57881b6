# ifom_validate: loads and validates a scenario and everything it names.
add_executable(ifom_validate ifom_validate.cpp)
target_link_libraries(ifom_validate PRIVATE ifom_core ifom_cli ifom_ats_core ifom_oc_core ifom_vobc_core
                                            ifom_warnings)

# ifom_param_doc: writes the parameter tables of docs/configuration.md from the spec.
add_executable(ifom_param_doc ifom_param_doc.cpp)
target_link_libraries(ifom_param_doc PRIVATE ifom_core ifom_warnings)
