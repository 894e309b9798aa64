# clang-tidy checks of `make analyze` (tools/analyze/analyze.py; docs/verification.md).
#
# bugprone-*: real-defect patterns (widening after a narrow multiplication,
#   macro arguments, memcmp of structs, suspicious sizeof/memset, ...), except
#   bugprone-easily-swappable-parameters, which flags every function with two
#   adjacent parameters of one type -- all of the numerics -- whatever its
#   callers do; the call sites are checked instead by
#   readability-suspicious-call-argument (an argument whose name matches
#   another parameter better than its own).
# cert-*: the CERT C rules clang-tidy knows, among them cert-err33-c (the
#   result of fclose, fprintf, ... ignored: used, or cast to void on purpose).
# misc-*: misplaced const, redundant expressions, unused parameters, ...
# clang-analyzer-* is not repeated here: `clang --analyze` runs the same
#   engine (core, unix, deadcode, security) on the same files.
# _POSIX_C_SOURCE and _XOPEN_SOURCE are the feature-test macros POSIX asks the
# program to define, not a use of the implementation's names.
Checks: >-
  -*,
  bugprone-*,
  -bugprone-easily-swappable-parameters,
  cert-*,
  misc-*,
  readability-suspicious-call-argument
WarningsAsErrors: ''
CheckOptions:
  - key: bugprone-reserved-identifier.AllowedIdentifiers
    value: '_POSIX_C_SOURCE;_XOPEN_SOURCE'
  - key: cert-dcl37-c.AllowedIdentifiers
    value: '_POSIX_C_SOURCE;_XOPEN_SOURCE'
  - key: cert-dcl51-cpp.AllowedIdentifiers
    value: '_POSIX_C_SOURCE;_XOPEN_SOURCE'
