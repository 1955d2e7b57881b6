add_subdirectory(validate)
