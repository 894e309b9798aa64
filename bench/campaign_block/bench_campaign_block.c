/*
 * bench_campaign_block.c -- what one mission of a campaign costs the worker
 * (igi-campaign-block, host_sim/campaign_run.h), in the build's precision.
 *
 *   bench_campaign_block [--out] PATH [--seeds N] [--reps R] [--scenario FILE]
 *
 * Timed, each the median of R repetitions (default 3) on one core:
 *   path_ms          mission_path_make: the trajectory and the constellation,
 *                    made once per block;
 *   block_ms         camp_run_block of seeds 1..N (default 20) with designs
 *                    A, B, C, best_estimate: the path, the N missions and the
 *                    block's sums (no file written);
 *   own_path_ms      the same N missions by mission_run each making its own
 *                    path, with no consumer but igi-sim's statistics (what a
 *                    run cost before the path was reused, outputs aside);
 *   none_ms          the N missions' truth and measurements alone (no
 *                    design) on a path made once, and none_own_ms each
 *                    making its own path.
 * Reported per mission (block_ms / N, own_path_ms / N) and as missions per
 * second on one core.  The default scenario is the all-random
 * tools/scenarios/f4_mission_random.yaml.  Timings are reported, never
 * judged: the exit status is 0 unless an argument or a run fails.
 */
#define _POSIX_C_SOURCE 199309L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../bench_time.h"
#include "campaign_run.h"
#include "campaign_stats.h"
#include "igi/config.h"
#include "igi/filter.h"
#include "mission.h"
#include "scenario.h"

#if IGI_REAL_IS_FLOAT
#define PREC "float"
#else
#define PREC "double"
#endif

#define MAX_REPS 21
#define MAX_SEEDS 1000

static sim_scenario sc;
static camp_block blk;

static int time_path(double *ms)
{
    mission_path p;
    char err[512];
    double t0 = bench_now_ms();
    int rc = mission_path_make(&p, &sc, err, sizeof err);
    *ms = bench_now_ms() - t0;
    if (rc != MIS_OK) {
        (void)fprintf(stderr, "bench_campaign_block: %s\n", err);
        return -1;
    }
    mission_path_free(&p);
    return 0;
}

static int time_block(size_t n, double *ms)
{
    camp_run_cfg c;
    char err[512];
    double t0;
    int rc;
    memset(&c, 0, sizeof c);
    c.sc = &sc;
    c.scenario_path = sc.path;
    c.design_on[MIS_DESIGN_A] = c.design_on[MIS_DESIGN_B] = c.design_on[MIS_DESIGN_C] = 1;
    c.lin = IGI_LIN_BEST_ESTIMATE;
    c.seed_first = 1;
    c.seed_count = n;
    c.quiet = 1;
    t0 = bench_now_ms();
    rc = camp_run_block(&blk, &c, err, sizeof err);
    *ms = bench_now_ms() - t0;
    if (rc != MIS_OK || blk.n_ok != n) {
        (void)fprintf(stderr, "bench_campaign_block: %s (%lu of %lu ok)\n",
                      rc != MIS_OK ? err : "runs failed", (unsigned long)blk.n_ok,
                      (unsigned long)n);
        camp_block_free(&blk);
        return -1;
    }
    camp_block_free(&blk);
    return 0;
}

/* n missions by mission_run: designs A, B, C (filters) or none, on path
 * (NULL: each makes its own). */
static int time_runs(size_t n, int filters, mission_path *path, double *ms)
{
    mission_opts o;
    char err[512];
    size_t i;
    double t0;
    mission_default_opts(&o);
    o.quiet = 1;
    o.path = path;
    o.run_design[MIS_DESIGN_A] = o.run_design[MIS_DESIGN_B] = o.run_design[MIS_DESIGN_C] =
        filters;
    o.has_linearization = 1;
    o.linearization = IGI_LIN_BEST_ESTIMATE;
    o.has_seed = 1;
    t0 = bench_now_ms();
    for (i = 0; i < n; ++i) {
        o.seed = 1u + (uint64_t)i;
        if (mission_run(&sc, &o, NULL, err, sizeof err) != MIS_OK) {
            (void)fprintf(stderr, "bench_campaign_block: %s\n", err);
            return -1;
        }
    }
    *ms = bench_now_ms() - t0;
    return 0;
}

int main(int argc, char **argv)
{
    const char *out_path = NULL;
    const char *scenario = IGI_SOURCE_DIR "/tools/scenarios/f4_mission_random.yaml";
    double t_path[MAX_REPS], t_block[MAX_REPS], t_own[MAX_REPS];
    double t_none[MAX_REPS], t_none_own[MAX_REPS];
    double path_ms, block_ms, own_ms, none_ms, none_own_ms;
    mission_path path;
    char err[512];
    int reps = 3, seeds = 20, i;
    FILE *fp;

    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            out_path = argv[++i];
        } else if (strcmp(argv[i], "--seeds") == 0 && i + 1 < argc) {
            seeds = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--reps") == 0 && i + 1 < argc) {
            reps = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--scenario") == 0 && i + 1 < argc) {
            scenario = argv[++i];
        } else if (argv[i][0] != '-' && out_path == NULL) {
            out_path = argv[i];
        } else {
            out_path = NULL;
            break;
        }
    }
    if (out_path == NULL || reps < 1 || reps > MAX_REPS || seeds < 1 || seeds > MAX_SEEDS) {
        (void)fprintf(stderr, "usage: bench_campaign_block [--out] PATH [--seeds N<=%d] "
                              "[--reps R<=%d] [--scenario FILE]\n",
                      MAX_SEEDS, MAX_REPS);
        return 2;
    }
    if (scenario_load(scenario, &sc, err, sizeof err) != SCN_OK) {
        (void)fprintf(stderr, "bench_campaign_block: %s\n", err);
        return 1;
    }
    if (mission_path_make(&path, &sc, err, sizeof err) != MIS_OK) {
        (void)fprintf(stderr, "bench_campaign_block: %s\n", err);
        return 1;
    }
    for (i = 0; i < reps; ++i) {
        if (time_path(&t_path[i]) != 0 || time_block((size_t)seeds, &t_block[i]) != 0 ||
            time_runs((size_t)seeds, 1, NULL, &t_own[i]) != 0 ||
            time_runs((size_t)seeds, 0, &path, &t_none[i]) != 0 ||
            time_runs((size_t)seeds, 0, NULL, &t_none_own[i]) != 0) {
            mission_path_free(&path);
            return 1;
        }
    }
    mission_path_free(&path);
    path_ms = bench_median(t_path, (size_t)reps);
    block_ms = bench_median(t_block, (size_t)reps);
    own_ms = bench_median(t_own, (size_t)reps);
    none_ms = bench_median(t_none, (size_t)reps);
    none_own_ms = bench_median(t_none_own, (size_t)reps);

    (void)printf("bench_campaign_block (%s, %d seeds x designs A, B, C, median of %d, %s)\n",
                 PREC, seeds, reps, scenario);
    (void)printf("  %-44s %10.2f ms\n", "path (trajectory + constellation), once", path_ms);
    (void)printf("  %-44s %10.2f ms  (%.2f ms per mission, %.1f missions/s/core)\n",
                 "block: path + missions + sums", block_ms, block_ms / seeds,
                 1000.0 * seeds / block_ms);
    (void)printf("  %-44s %10.2f ms  (%.2f ms per mission)\n",
                 "missions each making its own path", own_ms, own_ms / seeds);
    (void)printf("  %-44s %10.2f ms  (%.2f ms per mission)\n",
                 "truth + measurements on the path", none_ms, none_ms / seeds);
    (void)printf("  %-44s %10.2f ms  (%.2f ms per mission)\n",
                 "truth + measurements, own paths", none_own_ms, none_own_ms / seeds);

    fp = fopen(out_path, "w");
    if (fp == NULL) {
        (void)fprintf(stderr, "bench_campaign_block: cannot write %s\n", out_path);
        return 1;
    }
    (void)fprintf(fp, "{\n");
    (void)fprintf(fp, "  \"campaign_block_seeds_%s\": %d,\n", PREC, seeds);
    (void)fprintf(fp, "  \"campaign_block_reps_%s\": %d,\n", PREC, reps);
    (void)fprintf(fp, "  \"campaign_block_path_ms_%s\": %.6g,\n", PREC, path_ms);
    (void)fprintf(fp, "  \"campaign_block_ms_%s\": %.6g,\n", PREC, block_ms);
    (void)fprintf(fp, "  \"campaign_block_ms_per_mission_%s\": %.6g,\n", PREC, block_ms / seeds);
    (void)fprintf(fp, "  \"campaign_block_missions_per_s_per_core_%s\": %.6g,\n", PREC,
                  1000.0 * seeds / block_ms);
    (void)fprintf(fp, "  \"campaign_own_path_ms_per_mission_%s\": %.6g,\n", PREC, own_ms / seeds);
    (void)fprintf(fp, "  \"campaign_none_ms_per_mission_%s\": %.6g,\n", PREC, none_ms / seeds);
    (void)fprintf(fp, "  \"campaign_none_own_path_ms_per_mission_%s\": %.6g\n", PREC,
                  none_own_ms / seeds);
    (void)fprintf(fp, "}\n");
    if (fclose(fp) != 0) {
        return 1;
    }
    return 0;
}
