# tests/stream -- the filter input stream library (stream/).
# The memory-only suites run on the target too.
igi_add_unity_test(NAME test_stream_reader SOURCES test_stream_reader.c
  LIBS igi_stream TARGET LABELS stream)
igi_add_unity_test(NAME test_stream_pack SOURCES test_stream_pack.c
  LIBS igi_stream TARGET LABELS stream)
igi_add_unity_test(NAME test_stream_convert SOURCES test_stream_convert.c
  LIBS igi_stream TARGET LABELS stream)
# File sources and the committed streams: host only.
igi_add_unity_test(NAME test_stream_reader_file SOURCES test_stream_reader_file.c
  LIBS igi_stream LABELS stream)
igi_add_unity_test(NAME test_stream_writer SOURCES test_stream_writer.c
  LIBS igi_stream LABELS stream)
# igi-stream-pack leaves its output as it was when the input is bad.  The
# packer is a host build of firmware/target/replay/, added after tests/
# (cmake/TargetReplay.cmake): hence the host check, not if(TARGET).
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME stream_pack_keeps_output_on_bad_input
    COMMAND ${CMAKE_COMMAND} -DPACK=$<TARGET_FILE:igi_stream_pack>
            -DBAD=${CMAKE_CURRENT_SOURCE_DIR}/data/bad_field.txt
            -DGOOD=${PROJECT_SOURCE_DIR}/tests/golden/filter_stream_synth.txt
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pack_work
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_pack_keeps_output.cmake)
  set(_labels host ${IGI_PRECISION} stream replay)
  if(IGI_PRESET)
    list(APPEND _labels ${IGI_PRESET})
  endif()
  set_tests_properties(stream_pack_keeps_output_on_bad_input PROPERTIES LABELS "${_labels}")
endif()
