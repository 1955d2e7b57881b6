// The entry point every fuzz target defines (libFuzzer's): one input, any bytes. A
// target returns 0 for input its code refuses the documented way (an error naming the
// input) and lets anything else escape, an uncaught exception or a sanitizer finding:
// that is a bug. Built twice (tools/fuzz/CMakeLists.txt): with clang's libFuzzer and the
// sanitizers (IFOM_FUZZ=ON, tools/fuzz/run_fuzz.sh), and with the main build's compiler
// and replay_main.cpp, which feeds the committed corpus through the same entry point.
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);
