/*
 * rng.h -- seeded deterministic random numbers for the truth simulator.
 *
 * Generator: xoshiro256** (Blackman & Vigna 2018), state seeded from one
 * 64-bit seed by splitmix64.  Gaussians: Marsaglia-Tsang ziggurat (128
 * layers, tables built once by rng_init; exact tail by Marsaglia's method).
 * The same seed gives the same sequence bit for bit on a given platform
 * (only exp/log from libm are used, in the rare slow paths).
 */
#ifndef IGI_SIM_RNG_H
#define IGI_SIM_RNG_H

#include <stddef.h>
#include <stdint.h>

typedef struct sim_rng {
    uint64_t s[4];
} sim_rng;

/* Seed the generator (any seed, 0 included). */
void rng_seed(sim_rng *r, uint64_t seed);

/* Next raw 64-bit output. */
uint64_t rng_next_u64(sim_rng *r);

/* Uniform double in [0, 1) with 53 random bits. */
double rng_uniform(sim_rng *r);

/* Standard normal deviate N(0, 1). */
double rng_gauss(sim_rng *r);

/* n standard normal deviates into out[0..n-1]: the same values, in the
 * same order, as n successive rng_gauss calls (one call per step of the
 * truth model instead of one per source). */
void rng_gauss_fill(sim_rng *r, double *out, size_t n);

#endif /* IGI_SIM_RNG_H */
