# Post-processes fastddsgen 2.3's ifomTypeObject.cxx so that registerifomTypes() does
# its work once per process. The generated constructor of every IDL struct calls it,
# and its body re-adds the TypeObject of every type in the IDL: hundreds of
# microseconds per constructed sample (every take, copy and default construction;
# docs/performance.md). The TypeObjects are still registered, on first use, so they
# are announced for dynamic monitoring tools as before.
# usage: cmake -DFILE=<generated ifomTypeObject.cxx> -P register_types_once.cmake
file(READ "${FILE}" text)
string(FIND "${text}" "registerifomTypesBody" patched)
if(NOT patched EQUAL -1)
  return()
endif()
set(original "void registerifomTypes()\n{")
string(FIND "${text}" "${original}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "register_types_once: 'void registerifomTypes()' not found in ${FILE}; "
                      "fastddsgen's output changed, adapt idl/register_types_once.cmake")
endif()
set(replacement [=[
static void registerifomTypesBody();

// Patched at build time by idl/register_types_once.cmake: the body runs once.
void registerifomTypes()
{
    static std::once_flag once;
    std::call_once(once, registerifomTypesBody);
}

static void registerifomTypesBody()
{]=])
string(REPLACE "${original}" "${replacement}" text "${text}")
string(REPLACE "#include <utility>\n" "#include <mutex>\n#include <utility>\n" text "${text}")
file(WRITE "${FILE}" "${text}")
