/*
 * consumer.c -- a program outside the igi tree that uses the library the way
 * an integrator does: it includes <igi/...>, links igi::firmware (or the
 * pkg-config flags), and checks that it was compiled like the library (the
 * usage requirements travelled) and that the library works: the version,
 * the build signature, a design's state count and a U-D round trip.
 * Exit status 0 when all holds.
 */
#include <stdio.h>
#include <string.h>

#include "igi/filter.h"
#include "igi/ud.h"
#include "igi/version.h"

#ifndef IGI_CONSUMER_EXPECT_REAL_BYTES
#error "the consumer build names the precision it asked for (IGI_CONSUMER_EXPECT_REAL_BYTES)"
#endif

static int fails = 0;

static void check(int ok, const char *what)
{
    if (!ok) {
        (void)printf("igi consumer: FAILED: %s\n", what);
        ++fails;
    }
}

/* P = U D U^T of a 3x3 SPD matrix and back; the round trip is a few
 * rounding errors of the type (tolerance 64 eps relative to max |P|). */
static void check_ud_round_trip(void)
{
    static const igi_real p[9] = {
        IGI_R(4.0), IGI_R(1.0), IGI_R(0.5),
        IGI_R(1.0), IGI_R(3.0), IGI_R(0.25),
        IGI_R(0.5), IGI_R(0.25), IGI_R(2.0)
    };
    igi_real ud[IGI_UD_LEN(3)];
    igi_real back[9];
    size_t i;
    int close = 1;
    check(igi_ud_factor(3u, p, 3u, ud) == IGI_OK, "igi_ud_factor");
    check(igi_ud_to_cov(3u, ud, back, 3u) == IGI_OK, "igi_ud_to_cov");
    for (i = 0u; i < 9u; ++i) {
        if (IGI_FABS(back[i] - p[i]) > IGI_R(64.0) * IGI_REAL_EPS * IGI_R(4.0)) {
            close = 0;
        }
    }
    check(close, "U-D round trip within 64 eps");
}

int main(void)
{
    igi_version_info v;
    size_t n = 0u;

    memset(&v, 0, sizeof v);
    v.string = "(unknown)";
    check(igi_version_get(&v) == IGI_OK, "igi_version_get");
    check(v.major == (uint32_t)IGI_VERSION_MAJOR && v.minor == (uint32_t)IGI_VERSION_MINOR
          && v.patch == (uint32_t)IGI_VERSION_PATCH, "library version = header version");
    if (igi_abi_check(IGI_ABI_SIGNATURE) != IGI_OK) {
        /* Built otherwise than the library: no other call is safe. */
        (void)printf("igi consumer: FAILED: igi_abi_check: igi %s was built with igi_real "
                     "%u bytes, IGI_MAX_STATES %u, IGI_MAX_NOISE %u; this program with "
                     "%u, %u, %u\n", v.string, (unsigned)v.real_bytes,
                     (unsigned)v.max_states, (unsigned)v.max_noise,
                     (unsigned)sizeof(igi_real), (unsigned)IGI_MAX_STATES,
                     (unsigned)IGI_MAX_NOISE);
        return 1;
    }
    check(sizeof(igi_real) == (size_t)IGI_CONSUMER_EXPECT_REAL_BYTES,
          "igi_real of the precision the build asked for");
    check(v.real_bytes == (uint32_t)sizeof(igi_real), "library's igi_real = the consumer's");
    check(igi_filter_design_states(IGI_DESIGN_A, &n) == IGI_OK && n == 17u,
          "design A has 17 states");
    check_ud_round_trip();
    (void)printf("igi consumer: igi %s, igi_real %u bytes, IGI_MAX_STATES %u, "
                 "IGI_MAX_NOISE %u, signature 0x%08lx: %s\n",
                 v.string, (unsigned)v.real_bytes, (unsigned)v.max_states,
                 (unsigned)v.max_noise, (unsigned long)v.abi_signature,
                 (fails == 0) ? "OK" : "FAILED");
    return (fails == 0) ? 0 : 1;
}
