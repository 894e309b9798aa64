# tests/target_link -- the firmware library as LINKED: no allocation, no
# stdio, no assert symbols, checked on the objects with nm.
#
# Cross build: footprint ELFs (footprint_main.c) -- base (no library), A, B,
# C, D (the flight calls of one design; D's with the baro measurement), raw (design A's with the raw
# measurement entries), all (every public function) -- are
# linked with --gc-sections like any target program; tools/target_report.py
# measures the library's flash and RAM from their link maps.  Tests:
#   target_link_elf_clean         nm of every footprint ELF: nothing forbidden
#   target_link_archive_clean     nm -u of libigi_firmware.a: the library's
#                                 objects reference nothing forbidden
#   target_link_negative_control  an ELF that calls malloc and printf IS
#                                 flagged (the check can fail)
# Host builds: the archive check only (host nm).
set(_chk "${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake")
set(_labels link ${IGI_PRECISION})
if(IGI_PRESET)
  list(APPEND _labels ${IGI_PRESET})
endif()

if(CMAKE_CROSSCOMPILING)
  list(APPEND _labels target)
  set(_elfs)
  function(_igi_footprint name set design bad)
    add_executable(${name} footprint_main.c)
    target_compile_definitions(${name} PRIVATE FP_SET=${set} FP_DESIGN=${design})
    if(bad STREQUAL "RAW")
      target_compile_definitions(${name} PRIVATE FP_RAW=1)
    elseif(bad STREQUAL "BARO")
      target_compile_definitions(${name} PRIVATE FP_BARO=1)
    elseif(bad)
      target_compile_definitions(${name} PRIVATE FP_BAD=1)
    endif()
    target_link_libraries(${name} PRIVATE igi_firmware igi_strict igi_target_runtime)
    set_target_properties(${name} PROPERTIES SUFFIX ".elf")
    target_link_options(${name} PRIVATE "LINKER:-Map=$<TARGET_FILE:${name}>.map")
    set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS "${IGI_TARGET_LINKER_SCRIPT}")
  endfunction()
  _igi_footprint(footprint_base 0 IGI_DESIGN_A OFF)
  _igi_footprint(footprint_A 1 IGI_DESIGN_A OFF)
  _igi_footprint(footprint_B 1 IGI_DESIGN_B OFF)
  _igi_footprint(footprint_C 1 IGI_DESIGN_C OFF)
  _igi_footprint(footprint_D 1 IGI_DESIGN_D BARO)
  _igi_footprint(footprint_all 2 IGI_DESIGN_A OFF)
  _igi_footprint(footprint_raw 1 IGI_DESIGN_A RAW)
  _igi_footprint(footprint_bad 1 IGI_DESIGN_A ON)

  set(_files)
  foreach(t footprint_base footprint_A footprint_B footprint_C footprint_D footprint_all
          footprint_raw)
    list(APPEND _files "$<TARGET_FILE:${t}>")
  endforeach()
  list(JOIN _files "|" _files_arg)
  add_test(NAME target_link_elf_clean
    COMMAND ${CMAKE_COMMAND} -DNM=${IGI_ARM_NM} -DMODE=defined -DEXPECT=clean
            "-DFILES=${_files_arg}" -P "${_chk}")
  add_test(NAME target_link_negative_control
    COMMAND ${CMAKE_COMMAND} -DNM=${IGI_ARM_NM} -DMODE=defined -DEXPECT=dirty
            "-DFILES=$<TARGET_FILE:footprint_bad>" -P "${_chk}")
  set_tests_properties(target_link_elf_clean target_link_negative_control
    PROPERTIES LABELS "${_labels}")
  set(_nm "${IGI_ARM_NM}")
else()
  list(APPEND _labels host)
  set(_nm "${CMAKE_NM}")
endif()

add_test(NAME target_link_archive_clean
  COMMAND ${CMAKE_COMMAND} -DNM=${_nm} -DMODE=undefined -DEXPECT=clean
          "-DFILES=$<TARGET_FILE:igi_firmware>" -P "${_chk}")
set_tests_properties(target_link_archive_clean PROPERTIES LABELS "${_labels}")
