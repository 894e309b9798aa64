igi_add_unity_test(NAME test_status SOURCES test_status.c LIBS igi_firmware TARGET)
