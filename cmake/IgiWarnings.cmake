# IgiWarnings.cmake -- the project's binding warning set (helper brief,
# "Standards"), as an INTERFACE target that igi's own targets link PRIVATE.
# It is not applied globally so that an external Unity (UNITY_ROOT) compiles
# with its own flags.  -std=c99 comes from CMAKE_C_STANDARD 99 with
# extensions off.  The list itself is the firmware's
# (firmware/cmake/IgiStrictWarnings.cmake), which compiles its own sources
# with it.
include("${PROJECT_SOURCE_DIR}/firmware/cmake/IgiStrictWarnings.cmake")
add_library(igi_strict INTERFACE)
target_compile_options(igi_strict INTERFACE ${IGI_STRICT_C_WARNINGS})
