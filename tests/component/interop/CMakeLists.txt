# Interoperability (docs/interoperability.md): a Fast DDS writer as the plant's, read by
# a Fast DDS reader with dynamic types from discovery alone and by a Cyclone DDS reader
# built from the same IDL (when Cyclone DDS is found).
add_test(NAME component.interop.dynamic_types_read_fastdds
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_interop.sh object
                 $<TARGET_FILE:ifom_dynamic_reader>
                 $<TARGET_FILE:ifom_fastdds_state_publisher> ${IFOM_QOS_PROFILES})
set_tests_properties(component.interop.dynamic_types_read_fastdds
                     PROPERTIES LABELS component TIMEOUT 60)
if(NOT TARGET ifom_cyclone_monitor)
  return()
endif()
foreach(case object none full)
  add_test(NAME component.interop.cyclone_reads_fastdds_typeinfo_${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_interop.sh ${case}
                   $<TARGET_FILE:ifom_cyclone_monitor>
                   $<TARGET_FILE:ifom_fastdds_state_publisher> ${IFOM_QOS_PROFILES})
  set_tests_properties(component.interop.cyclone_reads_fastdds_typeinfo_${case}
                       PROPERTIES LABELS component TIMEOUT 60)
endforeach()
