add_subdirectory(config)
add_subdirectory(plant)
add_subdirectory(vobc)
add_subdirectory(report)
