# IgiStrictWarnings.cmake -- the project's binding warning set as a list,
# IGI_STRICT_C_WARNINGS: the firmware library compiles its own sources with
# it (PRIVATE: not forced on consumers), and the repository's INTERFACE
# target igi_strict (cmake/IgiWarnings.cmake) gives it to igi's other
# targets.  -std=c99 comes from C_STANDARD 99 with extensions off.
set(IGI_STRICT_C_WARNINGS
  -pedantic
  -Wall -Wextra -Werror
  -Wconversion -Wdouble-promotion -Wshadow
  -Wstrict-prototypes -Wmissing-prototypes
  -Wcast-qual -Wundef)
