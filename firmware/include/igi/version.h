/*
 * igi/version.h -- the library's version and its build signature.
 *
 * The version macros below are the one home of igi's version: the CMake
 * project (firmware/cmake/IgiVersion.cmake) reads them from this file, so
 * the package version, igi.pc and the library agree by construction.
 *
 * Build signature.  The structs of igi/filter.h and igi/ud.h change size
 * with the scalar type (IGI_USE_FLOAT), IGI_MAX_STATES and IGI_MAX_NOISE; a
 * caller compiled with another choice than the library would pass storage
 * of the wrong size (in the manner of Lua's luaL_checkversion, the library
 * refuses rather than crash).  IGI_ABI_SIGNATURE is evaluated in the
 * CALLER's compilation; igi_filter_init (a macro, igi/filter.h) passes it to
 * igi_filter_init_abi, and a UD-kernel-only user calls
 * igi_abi_check(IGI_ABI_SIGNATURE) once at start-up.  The library compares
 * it with the signature of its own compilation: IGI_ERR_ABI on a mismatch.
 * igi_filter_default_config (a macro too) fills a struct of the caller's
 * layout and passes it the same way to igi_filter_default_config_abi.
 *
 * The signature is FNV-1a over 32-bit words: each step h -> (h ^ v) * p is a
 * bijection of v for a given h and of h for a given v, so a change of any
 * ONE input word always changes the signature (a change of several collides
 * with probability 2^-32).
 */
#ifndef IGI_VERSION_H
#define IGI_VERSION_H

#include <stdint.h>

#include "igi/config.h"
#include "igi/status.h"
#include "igi/filter.h"
#include "igi/ud.h"

#define IGI_VERSION_MAJOR 0
#define IGI_VERSION_MINOR 6
#define IGI_VERSION_PATCH 0
#define IGI_VERSION_STRING "0.6.0"

/* One FNV-1a step on a 32-bit word (offset basis 2166136261, prime 16777619). */
#define IGI_ABI_FNV_BASIS UINT32_C(2166136261)
#define IGI_ABI_FNV(h, v) \
    ((uint32_t)(((uint32_t)(h) ^ (uint32_t)(v)) * UINT32_C(16777619)))

/* The signature of a configuration given by its inputs (exposed so that a
 * test can show each input matters). */
#define IGI_ABI_SIGNATURE_OF(real_bytes, max_states, max_noise, major, minor, patch, \
                             filter_bytes, scratch_bytes, ud_work_bytes)             \
    IGI_ABI_FNV(IGI_ABI_FNV(IGI_ABI_FNV(IGI_ABI_FNV(IGI_ABI_FNV(IGI_ABI_FNV(         \
    IGI_ABI_FNV(IGI_ABI_FNV(IGI_ABI_FNV(IGI_ABI_FNV_BASIS, (real_bytes)),            \
    (max_states)), (max_noise)), (major)), (minor)), (patch)), (filter_bytes)),      \
    (scratch_bytes)), (ud_work_bytes))

/* The signature of the compilation that expands it (an integer constant
 * expression). */
#define IGI_ABI_SIGNATURE                                                          \
    IGI_ABI_SIGNATURE_OF(sizeof(igi_real), IGI_MAX_STATES, IGI_MAX_NOISE,          \
                         IGI_VERSION_MAJOR, IGI_VERSION_MINOR, IGI_VERSION_PATCH,  \
                         sizeof(igi_filter), sizeof(igi_filter_scratch),           \
                         sizeof(igi_ud_work))

/* What the library was built as.  Its layout does not depend on the
 * configuration, so a caller of any build can read it (e.g. to word a
 * mismatch). */
typedef struct igi_version_info {
    uint32_t major;            /* IGI_VERSION_MAJOR of the library        */
    uint32_t minor;            /* IGI_VERSION_MINOR                       */
    uint32_t patch;            /* IGI_VERSION_PATCH                       */
    uint32_t abi_signature;    /* IGI_ABI_SIGNATURE of the library's build */
    uint32_t real_bytes;       /* sizeof(igi_real): 4 float, 8 double     */
    uint32_t max_states;       /* IGI_MAX_STATES                          */
    uint32_t max_noise;        /* IGI_MAX_NOISE                           */
    const char *string;        /* IGI_VERSION_STRING, static              */
} igi_version_info;

/*
 * igi_version_get -- the library's version and build configuration.
 * Returns IGI_OK; IGI_ERR_NULL (out).
 */
igi_status igi_version_get(igi_version_info *out);

/*
 * igi_abi_check -- whether a caller built with signature caller_signature
 * (its IGI_ABI_SIGNATURE) may use this library.
 * Returns IGI_OK (same signature); IGI_ERR_ABI (any other).
 */
igi_status igi_abi_check(uint32_t caller_signature);

#endif /* IGI_VERSION_H */
