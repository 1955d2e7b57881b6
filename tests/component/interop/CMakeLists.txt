# Interoperability with Cyclone DDS (docs/interoperability.md): a Fast DDS writer as
# the plant's, a Cyclone DDS reader built from the same IDL.
if(NOT TARGET ifom_cyclone_monitor)
  return()
endif()
foreach(case object none full)
  add_test(NAME component.interop.cyclone_reads_fastdds_typeinfo_${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_cyclone_interop.sh ${case}
                   $<TARGET_FILE:ifom_cyclone_monitor>
                   $<TARGET_FILE:ifom_fastdds_state_publisher> ${IFOM_QOS_PROFILES})
  set_tests_properties(component.interop.cyclone_reads_fastdds_typeinfo_${case}
                       PROPERTIES LABELS component TIMEOUT 60)
endforeach()
