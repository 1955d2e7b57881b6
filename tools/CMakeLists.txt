add_subdirectory(validate)
add_subdirectory(interop)
add_subdirectory(pingpong)
add_subdirectory(report)
