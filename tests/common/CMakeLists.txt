# tests/common -- host code shared by the test suites (and by the target
# replay harness of issue 5): the filter input stream reader.
#   igi_stream_reader       parsing and the memory source (no file I/O: links
#                           on the bare-metal target)
#   igi_stream_reader_file  the file source (fopen), for host replays
add_library(igi_stream_reader STATIC stream_reader.c)
target_include_directories(igi_stream_reader PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(igi_stream_reader PRIVATE igi_strict PUBLIC m)

add_library(igi_stream_reader_file STATIC stream_reader_file.c)
target_link_libraries(igi_stream_reader_file PRIVATE igi_strict PUBLIC igi_stream_reader)

# Memory text only, so it also runs on the target.
igi_add_unity_test(NAME test_stream_reader SOURCES test_stream_reader.c
  LIBS igi_stream_reader TARGET LABELS stream)
igi_add_unity_test(NAME test_stream_reader_file SOURCES test_stream_reader_file.c
  LIBS igi_stream_reader_file LABELS stream)
