/*
 * rp_text.h -- text building without stdio for the replay harness: append a
 * string, an unsigned or signed decimal, a "key=value" line, and the one
 * shared text buffer (the harness builds one line at a time).
 */
#ifndef IGI_RP_TEXT_H
#define IGI_RP_TEXT_H

#include <stddef.h>
#include <stdint.h>

#define RP_TEXT_BYTES 2048u

/* The shared line buffer (replay_main.c, rp_cycle.c, rp_report.c). */
extern char rp_text[RP_TEXT_BYTES];

/* Append s (truncated to fit cap with its NUL). */
void rp_cat(char *dst, size_t cap, const char *s);
void rp_cat_u32(char *dst, size_t cap, uint32_t v);
void rp_cat_i32(char *dst, size_t cap, int32_t v);
/* Append ",v": the next field of a CSV line. */
void rp_cat_csv_u32(char *dst, size_t cap, uint32_t v);
void rp_cat_csv_i32(char *dst, size_t cap, int32_t v);
/* Append "key=v\n". */
void rp_kv(char *dst, size_t cap, const char *key, uint32_t v);

#endif /* IGI_RP_TEXT_H */
