/*
 * igi_semihost.h -- ARM semihosting for the bare-metal test harness
 * (qemu-system-arm -semihosting-config enable=on,target=native).
 *
 * This directory (firmware/target/) is the only firmware code that does I/O;
 * the filter library never calls these functions.
 */
#ifndef IGI_SEMIHOST_H
#define IGI_SEMIHOST_H

#include <stddef.h>

/* Print a NUL-terminated string on the host's stdout (SYS_WRITE0). */
void igi_semihost_write0(const char *s);

/* Stop the emulator with exit status `code` (SYS_EXIT_EXTENDED,
 * ADP_Stopped_ApplicationExit).  Flushes igi_target_putchar's buffer first. */
void igi_semihost_exit(int code) __attribute__((noreturn));

/* Host files (SYS_OPEN / SYS_READ / SYS_WRITE / SYS_CLOSE / SYS_FLEN), paths
 * relative to qemu's working directory (the test's WORKING_DIRECTORY, by
 * default the repository root).  mode: "r", "rb", "w", "wb", "a", "ab".
 * open returns a handle >= 0 or -1; read returns the bytes read (0 at end of
 * file) or -1; write returns 0 when all bytes were written, else -1. */
int igi_semihost_open(const char *path, const char *mode);
long igi_semihost_read(int handle, void *buf, size_t len);
int igi_semihost_write(int handle, const void *buf, size_t len);
int igi_semihost_close(int handle);
long igi_semihost_flen(int handle);

/* Unity's output hooks (UNITY_OUTPUT_CHAR / UNITY_OUTPUT_FLUSH in the cross
 * build): characters are buffered and written one line at a time. */
void igi_target_putchar(int c);
void igi_target_flush(void);

#endif /* IGI_SEMIHOST_H */
