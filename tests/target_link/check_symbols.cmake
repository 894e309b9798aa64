# check_symbols.cmake -- fail when linked objects contain allocation or stdio
# symbols (the firmware library, as linked for the target, pulls in
# no malloc/free/calloc/realloc, no printf family, no puts, no fopen, no
# stdio at all, and no assert machinery).
#
#   cmake -DNM=<nm> -DMODE=defined|undefined -DEXPECT=clean|dirty
#         -DFILES="<file>|<file>..." -P check_symbols.cmake
#
# MODE defined:   `nm FILE` -- every symbol of a linked ELF (what the image
#                 contains after --gc-sections);
# MODE undefined: `nm -u FILE` -- every external reference of the objects of
#                 an archive (what the library asks the linker to pull in).
# EXPECT dirty is the negative control: the check must find something.
foreach(v NM MODE EXPECT FILES)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "check_symbols.cmake: -D${v}=... is required")
  endif()
endforeach()

# Allocation, the C stdio family (newlib's reentrant _r forms and glibc's
# _chk forms included), stdio's own objects, and assert/abort/exit.
set(_forbidden
  "^_?(malloc|free|calloc|realloc|reallocf|memalign|aligned_alloc|posix_memalign|valloc|pvalloc|sbrk)$"
  "^_(malloc|free|calloc|realloc|memalign|sbrk)_r$"
  "^__libc_(malloc|free|calloc|realloc)$"
  "^_?_?(v?f?s?n?printf|v?f?s?n?iprintf|v?asn?printf)(_r|_chk)?$"
  "^_(v?f?s?n?printf|v?f?s?n?iprintf|svfprintf|svfiprintf|vfprintf|vfiprintf)_r$"
  "^_?_?(v?f?s?scanf|v?f?s?iscanf)(_r)?$"
  "^_?_?(puts|fputs|putc|putchar|fputc|getc|getchar|fgetc|fgets|gets|ungetc)(_r|_unlocked|_chk)?$"
  "^_?_?(fopen|fdopen|freopen|fclose|fread|fwrite|fflush|fseek|ftell|rewind|setvbuf|setbuf|perror|tmpfile|remove|rename)(_r|_unlocked|64)?$"
  "^(__sinit|__sfp|__smakebuf_r|__swsetup_r|__sflush_r|__srefill_r|__swbuf_r|__sfvwrite_r|_fwalk|_fwalk_reent|__sglue|__sf|_IO_[A-Za-z_]*|stdin|stdout|stderr)$"
  "^_?_?(assert|__assert_func|__assert_fail|__assert_rtn|abort|exit|_exit|_Exit|atexit)$")

string(REPLACE "|" ";" FILES "${FILES}")
set(_hits)
foreach(f IN LISTS FILES)
  if(NOT EXISTS "${f}")
    message(FATAL_ERROR "check_symbols.cmake: ${f} does not exist")
  endif()
  if(MODE STREQUAL "undefined")
    execute_process(COMMAND "${NM}" -u "${f}" OUTPUT_VARIABLE _out RESULT_VARIABLE _rc ERROR_VARIABLE _err)
  else()
    execute_process(COMMAND "${NM}" "${f}" OUTPUT_VARIABLE _out RESULT_VARIABLE _rc ERROR_VARIABLE _err)
  endif()
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "check_symbols.cmake: ${NM} ${f} failed: ${_err}")
  endif()
  string(REPLACE "\n" ";" _lines "${_out}")
  set(_refs)
  foreach(l IN LISTS _lines)
    string(STRIP "${l}" l)
    if(l STREQUAL "" OR l MATCHES ":$")
      continue()   # blank, or an archive member header "x.c.o:"
    endif()
    string(REGEX REPLACE "^.* " "" sym "${l}")    # last field is the name
    string(REGEX REPLACE "@.*$" "" sym "${sym}")  # glibc symbol versions
    list(APPEND _refs "${sym}")
    foreach(re IN LISTS _forbidden)
      if(sym MATCHES "${re}")
        list(APPEND _hits "${sym} (${f})")
        break()
      endif()
    endforeach()
  endforeach()
  if(MODE STREQUAL "undefined")
    # Report only what the archive does not define itself.
    execute_process(COMMAND "${NM}" --defined-only "${f}" OUTPUT_VARIABLE _def)
    string(REPLACE "\n" ";" _dlines "${_def}")
    set(_defs)
    foreach(l IN LISTS _dlines)
      string(STRIP "${l}" l)
      if(NOT l STREQUAL "" AND NOT l MATCHES ":$")
        string(REGEX REPLACE "^.* " "" sym "${l}")
        list(APPEND _defs "${sym}")
      endif()
    endforeach()
    list(REMOVE_DUPLICATES _refs)
    if(_defs)
      list(REMOVE_ITEM _refs ${_defs})
    endif()
    list(SORT _refs)
    list(JOIN _refs " " _refs_s)
    message(STATUS "external references of ${f}: ${_refs_s}")
  endif()
endforeach()

list(LENGTH _hits _n)
if(EXPECT STREQUAL "clean")
  if(_n GREATER 0)
    list(JOIN _hits "\n  " _h)
    message(FATAL_ERROR "forbidden allocation/stdio/assert symbols found:\n  ${_h}")
  endif()
  list(LENGTH FILES _nf)
  message(STATUS "no allocation, stdio or assert symbols in ${_nf} file(s)")
elseif(EXPECT STREQUAL "dirty")
  if(_n EQUAL 0)
    message(FATAL_ERROR "negative control: the check found nothing in ${FILES}")
  endif()
  list(JOIN _hits ", " _h)
  message(STATUS "negative control flagged as expected: ${_h}")
else()
  message(FATAL_ERROR "check_symbols.cmake: EXPECT must be clean or dirty")
endif()
