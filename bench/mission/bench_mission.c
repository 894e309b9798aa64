/*
 * bench_mission.c -- wall time of the whole default mission (truth + three
 * filters), in the build's precision.
 *
 *   bench_filter_mission [--out] PATH [--runs N] [--scenario FILE]
 *
 * Each run is one mission_run() of tools/scenarios/f4_mission.yaml with no
 * output files (nothing is formatted or written): trajectory generation,
 * satellite selection, the 54-state truth propagation, the measurements and,
 * for "all", filters A, B and C fed from the same pass.  The same mission
 * with --design none (truth alone) is timed alongside, so that the filters'
 * share is visible.  Median (and minimum) of N runs (default 7) on one core,
 * in ms, and simulated seconds per wall second.  PATH gets a JSON object
 * whose keys carry the precision suffix (mission_all_ms_double, ...);
 * `make bench` merges the double and float fragments into
 * build/out/bench_filter_mission.json.  Timings are reported, never judged:
 * the exit status is 0 unless an argument or a run fails.
 */
#define _POSIX_C_SOURCE 199309L

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../bench_time.h"
#include "igi/config.h"
#include "mission.h"
#include "scenario.h"

#if IGI_REAL_IS_FLOAT
#define PREC "float"
#else
#define PREC "double"
#endif

#define DEFAULT_RUNS 7
#define MAX_RUNS 101

/* Median and minimum wall time of n runs of the scenario with o. */
static int time_runs(const sim_scenario *sc, const mission_opts *o, int n, double *median_ms,
                     double *min_ms, mission_result *res)
{
    double t[MAX_RUNS];
    char err[512];
    int i;
    for (i = 0; i < n; ++i) {
        double t0 = bench_now_ms();
        int rc = mission_run(sc, o, res, err, sizeof err);
        t[i] = bench_now_ms() - t0;
        if (rc != MIS_OK) {
            (void)fprintf(stderr, "bench_filter_mission: %s\n", err);
            return -1;
        }
    }
    *median_ms = bench_median(t, (size_t)n); /* sorts t */
    *min_ms = t[0];
    return 0;
}

int main(int argc, char **argv)
{
    static sim_scenario sc;
    const char *out_path = NULL;
    const char *scenario = IGI_SOURCE_DIR "/tools/scenarios/f4_mission.yaml";
    mission_opts o_all, o_none;
    mission_result res;
    double all_med, all_min, none_med, none_min, sim_s;
    char err[512];
    int runs = DEFAULT_RUNS, i;
    FILE *fp;

    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            out_path = argv[++i];
        } else if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
            runs = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--scenario") == 0 && i + 1 < argc) {
            scenario = argv[++i];
        } else if (argv[i][0] != '-' && out_path == NULL) {
            out_path = argv[i];
        } else {
            (void)fprintf(stderr,
                          "usage: bench_filter_mission [--out] PATH [--runs N] [--scenario FILE]\n");
            return 2;
        }
    }
    if (out_path == NULL || runs < 1 || runs > MAX_RUNS) {
        (void)fprintf(stderr, "usage: bench_filter_mission [--out] PATH [--runs N<=%d]\n",
                      MAX_RUNS);
        return 2;
    }
    if (scenario_load(scenario, &sc, err, sizeof err) != SCN_OK) {
        (void)fprintf(stderr, "bench_filter_mission: %s\n", err);
        return 1;
    }
    mission_default_opts(&o_all);
    o_all.quiet = 1;
    o_all.run_design[MIS_DESIGN_A] = o_all.run_design[MIS_DESIGN_B] =
        o_all.run_design[MIS_DESIGN_C] = 1;
    o_none = o_all;
    o_none.run_design[MIS_DESIGN_A] = o_none.run_design[MIS_DESIGN_B] =
        o_none.run_design[MIS_DESIGN_C] = 0;

    if (time_runs(&sc, &o_none, runs, &none_med, &none_min, &res) != 0 ||
        time_runs(&sc, &o_all, runs, &all_med, &all_min, &res) != 0) {
        return 1;
    }
    sim_s = sc.duration_s;

    (void)printf("bench_filter_mission (%s, %d runs, %s)\n", PREC, runs, scenario);
    (void)printf("  %-34s %10s %10s %14s\n", "mission", "median ms", "min ms", "sim s / wall s");
    (void)printf("  %-34s %10.2f %10.2f %14.0f\n", "truth + measurements (none)", none_med,
                 none_min, sim_s / (none_med * 1e-3));
    (void)printf("  %-34s %10.2f %10.2f %14.0f\n", "truth + filters A, B, C (all)", all_med,
                 all_min, sim_s / (all_med * 1e-3));
    (void)printf("  filters' share: %.2f ms per mission (%zu cycles, %zu samples)\n",
                 all_med - none_med, res.n_cycles, res.n_samples);

    fp = fopen(out_path, "w");
    if (fp == NULL) {
        (void)fprintf(stderr, "bench_filter_mission: cannot write %s\n", out_path);
        return 1;
    }
    (void)fprintf(fp, "{\n");
    (void)fprintf(fp, "  \"mission_runs_%s\": %d,\n", PREC, runs);
    (void)fprintf(fp, "  \"mission_sim_s_%s\": %.6g,\n", PREC, sim_s);
    (void)fprintf(fp, "  \"mission_samples_%s\": %zu,\n", PREC, res.n_samples);
    (void)fprintf(fp, "  \"mission_cycles_%s\": %zu,\n", PREC, res.n_cycles);
    (void)fprintf(fp, "  \"mission_none_ms_%s\": %.6g,\n", PREC, none_med);
    (void)fprintf(fp, "  \"mission_none_min_ms_%s\": %.6g,\n", PREC, none_min);
    (void)fprintf(fp, "  \"mission_all_ms_%s\": %.6g,\n", PREC, all_med);
    (void)fprintf(fp, "  \"mission_all_min_ms_%s\": %.6g,\n", PREC, all_min);
    (void)fprintf(fp, "  \"mission_filters_ms_%s\": %.6g,\n", PREC, all_med - none_med);
    (void)fprintf(fp, "  \"mission_all_sim_s_per_wall_s_%s\": %.6g\n", PREC,
                  sim_s / (all_med * 1e-3));
    (void)fprintf(fp, "}\n");
    if (fclose(fp) != 0) {
        return 1;
    }
    return 0;
}
