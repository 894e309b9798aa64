/*
 * rng.c -- xoshiro256** + ziggurat normal deviates (see rng.h).
 */
#include "rng.h"

#include <math.h>

static uint64_t rotl64(uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

static uint64_t splitmix64(uint64_t *x)
{
    uint64_t z = (*x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

void rng_seed(sim_rng *r, uint64_t seed)
{
    uint64_t x = seed;
    int i;
    for (i = 0; i < 4; ++i) {
        r->s[i] = splitmix64(&x);
    }
}

uint64_t rng_next_u64(sim_rng *r)
{
    uint64_t *s = r->s;
    uint64_t result = rotl64(s[1] * 5U, 7) * 9U;
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = rotl64(s[3], 45);
    return result;
}

double rng_uniform(sim_rng *r)
{
    return (double)(rng_next_u64(r) >> 11) * (1.0 / 9007199254740992.0);
}

/* ---- Ziggurat for the standard normal --------------------------------
 * 128 layers of equal area ZIG_V under f(x) = exp(-x^2/2) (unnormalized);
 * ZIG_R is the start of the tail.  Layer i spans [x[i+1], x[i]] in height
 * f(x[i]) .. f(x[i+1]); layer 0 is the base strip plus the tail, given
 * the pseudo-width x[0] = V / f(R).  Constants from Marsaglia & Tsang (2000). */
#define ZIG_N 128
#define ZIG_R 3.442619855899
#define ZIG_V 9.91256303526217e-3

static double zig_x[ZIG_N + 1];
static double zig_ratio[ZIG_N];
static int zig_ready = 0;

static void zig_build(void)
{
    int i;
    double f = exp(-0.5 * ZIG_R * ZIG_R);
    zig_x[0] = ZIG_V / f;
    zig_x[1] = ZIG_R;
    for (i = 2; i < ZIG_N; ++i) {
        /* f(x[i]) = V / x[i-1] + f(x[i-1]) */
        double fi = ZIG_V / zig_x[i - 1] + exp(-0.5 * zig_x[i - 1] * zig_x[i - 1]);
        zig_x[i] = sqrt(-2.0 * log(fi));
    }
    zig_x[ZIG_N] = 0.0;
    for (i = 0; i < ZIG_N; ++i) {
        zig_ratio[i] = zig_x[i + 1] / zig_x[i];
    }
    zig_ready = 1;
}

/* The ziggurat's draw from the 64 bits b: layer i from the low 7 bits, u
 * uniform in (-1, 1) from the upper 53.  The common case (inside the
 * layer's rectangle: 97.2 %, the mean of zig_ratio) returns 1 with *x set. */
static int zig_rect(uint64_t b, unsigned int *i, double *u, double *x)
{
    *i = (unsigned int)(b & (ZIG_N - 1));
    *u = 2.0 * ((double)(b >> 11) * (1.0 / 9007199254740992.0)) - 1.0;
    if (fabs(*u) < zig_ratio[*i]) {
        *x = *u * zig_x[*i];
        return 1;
    }
    return 0;
}

/* The rare cases, layer i and u of a draw outside its rectangle: the tail
 * (layer 0) or the wedge test, drawing further uniforms from r.  Returns 1
 * with *x set when the draw is accepted, 0 when it is rejected. */
static int zig_edge(sim_rng *r, unsigned int i, double u, double *x)
{
    if (i == 0) {
        /* tail beyond R (Marsaglia 1964) */
        double xt, yt;
        do {
            xt = log(1.0 - rng_uniform(r)) / ZIG_R;   /* log of (0,1] */
            yt = log(1.0 - rng_uniform(r));
        } while (-2.0 * yt < xt * xt);
        *x = (u < 0.0) ? xt - ZIG_R : ZIG_R - xt;
        return 1;
    }
    *x = u * zig_x[i];
    {
        double f0 = exp(-0.5 * (zig_x[i] * zig_x[i] - *x * *x));
        double f1 = exp(-0.5 * (zig_x[i + 1] * zig_x[i + 1] - *x * *x));
        return f1 + rng_uniform(r) * (f0 - f1) < 1.0;
    }
}

double rng_gauss(sim_rng *r)
{
    double x;
    rng_gauss_fill(r, &x, 1);
    return x;
}

/* The fast path works on a local copy of the state (kept in registers);
 * the rare edge cases get the state back for their extra uniforms. */
void rng_gauss_fill(sim_rng *r, double *out, size_t n)
{
    sim_rng st = *r;
    size_t k;
    if (!zig_ready) {
        zig_build();
    }
    for (k = 0; k < n; ++k) {
        for (;;) {
            unsigned int i;
            double u, x;
            if (zig_rect(rng_next_u64(&st), &i, &u, &x)) {
                out[k] = x;
                break;
            }
            if (zig_edge(&st, i, u, &x)) {
                out[k] = x;
                break;
            }
        }
    }
    *r = st;
}
