# stream/ -- the filter input stream library (docs/filter_inputs.md): the
# reader (text, from memory or a file), the writer, the packed binary form and
# the one conversion between records and the filter's API.  Host and cross
# builds; it depends on the firmware's public types only.  Its tests are in
# tests/stream/.
add_library(igi_stream STATIC
  src/linearization.c
  src/reader.c
  src/reader_file.c
  src/writer.c
  src/pack.c
  src/convert.c)
target_include_directories(igi_stream PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(igi_stream PRIVATE igi_strict PUBLIC igi_firmware m)
