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
