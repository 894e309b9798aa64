/*
 * test_rng.c -- the simulator's seeded generator (host_sim/rng.c):
 * splitmix64 seeding, reproducibility, uniform and normal distributions.
 */
#include "unity.h"

#include <math.h>
#include <string.h>

#include "rng.h"

void setUp(void)
{
}

void tearDown(void)
{
}

static void test_seeding_uses_splitmix64(void)
{
    /* splitmix64's first output from state 0 is 0xE220A8397B1DCDAF
     * (Vigna's reference implementation) */
    sim_rng r;
    rng_seed(&r, 0U);
    TEST_ASSERT_TRUE(r.s[0] == 0xE220A8397B1DCDAFULL);
}

static void test_same_seed_same_sequence_other_seed_other_sequence(void)
{
    sim_rng a, b, c;
    double va[1000], vb[1000], vc[1000];
    int i;
    rng_seed(&a, 12345U);
    rng_seed(&b, 12345U);
    rng_seed(&c, 12346U);
    for (i = 0; i < 1000; ++i) {
        va[i] = rng_gauss(&a);
        vb[i] = rng_gauss(&b);
        vc[i] = rng_gauss(&c);
    }
    TEST_ASSERT_EQUAL_MEMORY(va, vb, sizeof va);
    TEST_ASSERT_TRUE(memcmp(va, vc, sizeof va) != 0);
}

static void test_uniform_is_in_unit_interval_with_right_moments(void)
{
    /* 1e6 draws: mean 1/2 (sd 2.9e-4), variance 1/12 (sd 7.5e-5); 5 sd */
    sim_rng r;
    double s = 0.0, s2 = 0.0;
    const int n = 1000000;
    int i;
    rng_seed(&r, 7U);
    for (i = 0; i < n; ++i) {
        double u = rng_uniform(&r);
        TEST_ASSERT_TRUE(u >= 0.0 && u < 1.0);
        s += u;
        s2 += u * u;
    }
    TEST_ASSERT_DOUBLE_WITHIN(1.5e-3, 0.5, s / n);
    TEST_ASSERT_DOUBLE_WITHIN(3.8e-4, 1.0 / 12.0, s2 / n - (s / n) * (s / n));
}

static void test_gauss_histogram_passes_chi_square_and_tails(void)
{
    /* 2e6 draws into 40 bins of width 0.2 on [-4, 4] plus two tails;
     * chi-square with 41 degrees of freedom: 99.99 % point is about 80.
     * Beyond |x| > 3.5 (the ziggurat's tail algorithm starts at 3.44):
     * expected 2e6 * 4.65e-4 = 930, sd 30: tolerance 5 sd. */
    sim_rng r;
    static long h[42];
    const long n = 2000000;
    long i, tail = 0;
    double chi = 0.0, s = 0.0, s2 = 0.0, s4 = 0.0;
    int b;
    rng_seed(&r, 2024U);
    memset(h, 0, sizeof h);
    for (i = 0; i < n; ++i) {
        double g = rng_gauss(&r);
        int k = (int)floor((g + 4.0) / 0.2);
        s += g;
        s2 += g * g;
        s4 += g * g * g * g;
        if (fabs(g) > 3.5) {
            tail++;
        }
        if (k < 0) {
            k = 40;
        } else if (k > 39) {
            k = 41;
        }
        h[k]++;
    }
    for (b = 0; b < 42; ++b) {
        double p;
        if (b < 40) {
            double lo = -4.0 + 0.2 * b, hi = lo + 0.2;
            p = 0.5 * (erfc(-hi / sqrt(2.0)) - erfc(-lo / sqrt(2.0)));
        } else {
            p = 0.5 * erfc(4.0 / sqrt(2.0));
        }
        chi += ((double)h[b] - p * (double)n) * ((double)h[b] - p * (double)n) / (p * (double)n);
    }
    TEST_ASSERT_TRUE(chi < 80.0);
    TEST_ASSERT_DOUBLE_WITHIN(5.0 * 30.5, 2e6 * erfc(3.5 / sqrt(2.0)), (double)tail);
    /* moments: sd of mean 7e-4, of variance 1e-3, of 4th moment 6.9e-3 */
    TEST_ASSERT_DOUBLE_WITHIN(3.5e-3, 0.0, s / (double)n);
    TEST_ASSERT_DOUBLE_WITHIN(5e-3, 1.0, s2 / (double)n);
    TEST_ASSERT_DOUBLE_WITHIN(3.5e-2, 3.0, s4 / (double)n);
}

static void test_gauss_fill_gives_the_values_and_state_of_successive_calls(void)
{
    /* the per-step batch of the truth model: 5000 draws (tail and wedge
     * cases included, ~3 % of them) equal to the last bit, and the state
     * after it the same, so that later draws agree too; n = 0 draws none */
    sim_rng a, b;
    static double va[5000], vb[5000];
    double z = 0.0;
    int i;
    rng_seed(&a, 2024U);
    rng_seed(&b, 2024U);
    for (i = 0; i < 5000; ++i) {
        va[i] = rng_gauss(&a);
    }
    rng_gauss_fill(&b, vb, 3000);
    rng_gauss_fill(&b, vb + 3000, 2000);
    TEST_ASSERT_EQUAL_MEMORY(va, vb, sizeof va);
    TEST_ASSERT_EQUAL_MEMORY(a.s, b.s, sizeof a.s);
    rng_gauss_fill(&b, &z, 0);
    TEST_ASSERT_EQUAL_MEMORY(a.s, b.s, sizeof a.s);
    TEST_ASSERT_TRUE(z == 0.0);
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_seeding_uses_splitmix64);
    RUN_TEST(test_same_seed_same_sequence_other_seed_other_sequence);
    RUN_TEST(test_uniform_is_in_unit_interval_with_right_moments);
    RUN_TEST(test_gauss_histogram_passes_chi_square_and_tails);
    RUN_TEST(test_gauss_fill_gives_the_values_and_state_of_successive_calls);
    return UNITY_END();
}
