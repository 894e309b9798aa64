/*
 * rp_text.c -- text building without stdio (rp_text.h).
 */
#include "rp_text.h"

#include <string.h>

char rp_text[RP_TEXT_BYTES];

void rp_cat(char *dst, size_t cap, const char *s)
{
    size_t used = strlen(dst), l = strlen(s);
    if (used + l + 1u > cap) {
        l = cap - used - 1u;
    }
    memcpy(dst + used, s, l);
    dst[used + l] = '\0';
}

void rp_cat_u32(char *dst, size_t cap, uint32_t v)
{
    char num[12];
    size_t i = sizeof num - 1u;
    num[i] = '\0';
    do {
        num[--i] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0u);
    rp_cat(dst, cap, num + i);
}

void rp_cat_i32(char *dst, size_t cap, int32_t v)
{
    if (v < 0) {
        rp_cat(dst, cap, "-");
        rp_cat_u32(dst, cap, (uint32_t)(-(v + 1)) + 1u);
    } else {
        rp_cat_u32(dst, cap, (uint32_t)v);
    }
}

void rp_cat_csv_u32(char *dst, size_t cap, uint32_t v)
{
    rp_cat(dst, cap, ",");
    rp_cat_u32(dst, cap, v);
}

void rp_cat_csv_i32(char *dst, size_t cap, int32_t v)
{
    rp_cat(dst, cap, ",");
    rp_cat_i32(dst, cap, v);
}

void rp_kv(char *dst, size_t cap, const char *key, uint32_t v)
{
    rp_cat(dst, cap, key);
    rp_cat(dst, cap, "=");
    rp_cat_u32(dst, cap, v);
    rp_cat(dst, cap, "\n");
}
