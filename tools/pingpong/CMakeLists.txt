# ifom_pingpong: round-trip time of one lock-step DDS hop (see docs/interoperability.md
# and PLATFORM.md for the figures measured on this machine).
add_executable(ifom_pingpong ifom_pingpong.cpp)
target_compile_definitions(ifom_pingpong PRIVATE IFOM_QOS_PROFILES="${IFOM_QOS_PROFILES}")
target_link_libraries(ifom_pingpong PRIVATE ifom_idl fastrtps Threads::Threads ifom_warnings)
