add_library(ifom_test_support STATIC process.cpp)
target_include_directories(ifom_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ifom_test_support PRIVATE ifom_warnings)

# A link that delays and loses frames, for kernels without netem (lossy_link.cpp).
add_executable(lossy_link lossy_link.cpp)
target_link_libraries(lossy_link PRIVATE ifom_warnings)
