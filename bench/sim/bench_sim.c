/*
 * bench_sim.c -- wall time of the truth simulator's inner work over the
 * whole default mission:
 *
 *   bench_sim [--out] PATH [--runs N] [--scenario FILE] [--no-numpy]
 *
 * The trajectory of tools/scenarios/f4_mission.yaml is generated once (not
 * timed).  Each timed run: truth_init_state, then for every sample
 * truth_step (54 states, noise on), every reselection interval
 * constellation_select, every measurement interval meas_generate (8
 * measurements, none while jammed).  Median and minimum wall time of N
 * runs (default 21) on one core, and the median CPU time of the thread;
 * the truth propagation alone is timed too.
 * Instruction counts (machine-independent, for before/after comparisons):
 *   valgrind --tool=callgrind --toggle-collect=one_run bench_sim OUT --runs 1 --no-numpy
 * counts three passes (the warm-up and one timed pass with measurements,
 * one timed pass of the truth alone).
 * If the scenario cannot be loaded or flown, a synthetic straight-and-turns
 * path of the same length is used instead and the JSON says so.
 * The numpy reference (tools/igi/reference/bench_truth_np.py: the same scheme,
 * noise included, measurements not) is run for its time per step; the
 * ratio is per step.  Keys carry the precision suffix of the build (the
 * simulator itself is always double).  Timings are reported, not judged.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../bench_time.h"
#include "constellation.h"
#include "igi/config.h"
#include "measurements.h"
#include "rng.h"
#include "scenario.h"
#include "trajectory.h"
#include "truth_model.h"

#if IGI_REAL_IS_FLOAT
#define PREC "float"
#else
#define PREC "double"
#endif

#define DEFAULT_RUNS 21
#define MAX_RUNS 101

static sim_scenario sc;
static truth_model tm;

/* A synthetic path when the scenario cannot be flown: 819 ft/s east at
 * 23,335 ft, 3-g level turns of 90 s every 300 s (coordinated, specific
 * force = centripetal + 1 g up; frame terms left out). */
static void synthetic_path(sim_traj_sample *out, size_t n, double dt)
{
    size_t k;
    double psi = 0.5 * SIM_PI, lat = 42.5 * SIM_DEG, lon = -71.0 * SIM_DEG;
    const double v = 819.0, g = SIM_G_FPS2, R = SIM_R_SPHERE_FT;
    for (k = 0; k < n; ++k) {
        double t = dt * (double)k;
        double in_turn = fmod(t, 300.0) > 200.0 && fmod(t, 300.0) < 290.0 ? 1.0 : 0.0;
        double psid = in_turn * g * sqrt(8.0) / v;
        sim_traj_sample *s = &out[k];
        memset(s, 0, sizeof *s);
        s->t_s = t;
        s->lat_rad = lat;
        s->lon_rad = lon;
        s->alt_ft = 23335.0;
        s->v_enu_fps[0] = v * sin(psi);
        s->v_enu_fps[1] = v * cos(psi);
        s->speed_fps = v;
        s->heading_rad = psi;
        s->fsp_enu_fps2[0] = v * psid * cos(psi);
        s->fsp_enu_fps2[1] = -v * psid * sin(psi);
        s->fsp_enu_fps2[2] = g;
        psi += psid * dt;
        lat += s->v_enu_fps[1] / R * dt;
        lon += s->v_enu_fps[0] / (R * cos(lat)) * dt;
    }
}

typedef struct run_cfg {
    const sim_traj_sample *traj;
    size_t n;
    const sim_source *src;
    const double *x0;
    truth_params p;
    constellation cons;
    meas_cfg mcfg;
    double meas_dt, resel_dt;
    const double *jam_s, *jam_e;
    size_t n_jam;
} run_cfg;

/* One pass; with_meas = 0 times the truth alone.  Returns measurements made. */
static long one_run(const run_cfg *c, int with_meas, uint64_t seed, double *checksum)
{
    static sim_meas meas[MEAS_PER_EPOCH];
    sim_rng mr;
    int ids[4] = {0, 1, 2, 3};
    double next_meas = 0.0, next_sel = 0.0;
    long nm = 0;
    size_t k;
    rng_seed(&mr, seed ^ 0x5eedULL);
    if (truth_init_state(&tm, c->src, &c->p, &c->traj[0], seed, c->x0) != TRUTH_OK) {
        return -1;
    }
    for (k = 1; k < c->n; ++k) {
        const sim_traj_sample *s = &c->traj[k];
        if (truth_step(&tm, &c->traj[k - 1], s) != TRUTH_OK) {
            return -1;
        }
        if (!with_meas) {
            continue;
        }
        if (s->t_s + 1e-9 >= next_sel) {
            if (constellation_select(&c->cons, s->t_s, s->lat_rad, s->lon_rad, s->alt_ft, ids,
                                     NULL) != 0) {
                return -1;
            }
            next_sel += c->resel_dt;
        }
        if (s->t_s + 1e-9 >= next_meas) {
            size_t n = 0;
            int jam = meas_is_jammed(s->t_s, c->jam_s, c->jam_e, c->n_jam);
            if (meas_generate(&c->cons, &c->mcfg, s, truth_state(&tm), ids, 4, jam, &mr, meas,
                              MEAS_PER_EPOCH, &n) != MEAS_OK) {
                return -1;
            }
            nm += (long)n;
            if (n > 0) {
                *checksum += meas[0].value;
            }
            next_meas += c->meas_dt;
        }
    }
    *checksum += truth_state(&tm)[TS_DH];
    return nm;
}

/* Wall time (median, minimum) and CPU time of this thread (median) of
 * `runs` passes.  On a shared machine the wall time includes the time the
 * scheduler gives to other processes; the CPU time does not. */
static int time_it(const run_cfg *c, int with_meas, int runs, double *med, double *mn,
                   double *cpu_med, long *nm)
{
    double t[MAX_RUNS], tc[MAX_RUNS], chk = 0.0;
    int i;
    for (i = 0; i < runs; ++i) {
        double t0 = (bench_clock_ns(CLOCK_MONOTONIC) * 1e-6), c0 = (bench_clock_ns(CLOCK_THREAD_CPUTIME_ID) * 1e-6);
        *nm = one_run(c, with_meas, 77208U, &chk);
        tc[i] = (bench_clock_ns(CLOCK_THREAD_CPUTIME_ID) * 1e-6) - c0;
        t[i] = (bench_clock_ns(CLOCK_MONOTONIC) * 1e-6) - t0;
        if (*nm < 0) {
            return -1;
        }
    }
    *med = bench_median(t, (size_t)runs);
    *mn = t[0];
    *cpu_med = bench_median(tc, (size_t)runs);
    return chk == chk ? 0 : -1;   /* keeps the result live */
}

/* ms per step of the numpy reference, or -1 */
static double numpy_ms_per_step(void)
{
    char cmd[1024], line[256];
    const char *py = IGI_SOURCE_DIR "/.venv/bin/python";
    FILE *pp, *probe = fopen(py, "r");
    double v = -1.0;
    if (probe != NULL) {
        (void)fclose(probe);
    } else {
        py = "python3";
    }
    (void)snprintf(cmd, sizeof cmd,
                   "PYTHONPATH=%s/tools %s -m igi.reference.bench_truth_np --steps 1500 --runs 3",
                   IGI_SOURCE_DIR, py);
    pp = popen(cmd, "r");
    if (pp == NULL) {
        return -1.0;
    }
    while (fgets(line, sizeof line, pp) != NULL) {
        if (sscanf(line, "ms_per_step %lf", &v) == 1) {
            break;
        }
    }
    (void)pclose(pp);
    return v;
}

/* the measured figures of one bench_sim invocation */
typedef struct {
    int runs;
    const char *traj_kind;
    size_t n;
    double all_med, all_min, all_cpu, tr_med, tr_min, tr_cpu, sim_s, np_ms;
    long nm;
} sim_figures;

/* --out PATH, --runs N, --scenario FILE, --no-numpy; 0, or 2 after the usage line */
static int parse_args(int argc, char **argv, const char **out_path, int *runs,
                      const char **scenario, int *use_numpy)
{
    int i;
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            *out_path = argv[++i];
        } else if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
            *runs = atoi(argv[++i]);
        } else if (strcmp(argv[i], "--scenario") == 0 && i + 1 < argc) {
            *scenario = argv[++i];
        } else if (strcmp(argv[i], "--no-numpy") == 0) {
            *use_numpy = 0;
        } else if (argv[i][0] != '-' && *out_path == NULL) {
            *out_path = argv[i];
        } else {
            *out_path = NULL;
            break;
        }
    }
    if (*out_path == NULL || *runs < 1 || *runs > MAX_RUNS) {
        (void)fprintf(stderr, "usage: bench_sim [--out] PATH [--runs N<=%d] [--scenario FILE] "
                              "[--no-numpy]\n", MAX_RUNS);
        return 2;
    }
    return 0;
}

/* The scenario's trajectory (malloc'd, *n samples), or NULL: synthetic path. */
static sim_traj_sample *scenario_traj(const char *scenario, size_t *n)
{
    sim_traj_sample *traj = NULL;
    char err[512];
    if (scenario_load(scenario, &sc, err, sizeof err) == SCN_OK) {
        size_t cap = traj_sample_count(&sc);
        traj = (sim_traj_sample *)malloc(cap * sizeof *traj);
        if (traj == NULL || traj_generate(&sc, traj, cap, n, err, sizeof err) != TRAJ_OK ||
            *n < 2) {
            (void)fprintf(stderr, "bench_sim: trajectory failed (%s): synthetic path\n", err);
            free(traj);
            traj = NULL;
        }
    } else {
        (void)fprintf(stderr, "bench_sim: %s: synthetic path\n", err);
    }
    return traj;
}

/* Run and constellation configuration from the loaded scenario; 0 or 1. */
static int config_from_scenario(run_cfg *c, constellation_cfg *cc, double x0[TS_COUNT],
                                double jam_s[SIM_MAX_JAM], double jam_e[SIM_MAX_JAM])
{
    static double drawn[TS_COUNT];
    sim_rng r0;
    size_t j;
    rng_seed(&r0, sc.seed);
    for (j = 0; j < TS_COUNT; ++j) {
        drawn[j] = sc.sources[j].draw_x0 ? sc.sources[j].sigma0 * rng_gauss(&r0) : 0.0;
    }
    if (scenario_initial_state(&sc, drawn, x0) != SCN_OK) {
        return 1;
    }
    c->src = sc.sources;
    c->p.k1_ps = sc.k1_ps;
    c->p.k2_ps2 = sc.k2_ps2;
    c->p.k3_ps3 = sc.k3_ps3;
    c->p.derive_nav_x0 = 0;
    cc->epoch_s = sc.gps_epoch_s;
    cc->period_s = sc.constellation.period_s;
    cc->incl_rad = sc.constellation.inclination_rad;
    cc->plane_spacing_rad = sc.constellation.plane_spacing_rad;
    cc->phase_step_rad = sc.constellation.phase_step_rad;
    cc->raan0_rad = sc.constellation.raan0_rad;
    cc->u0_rad = sc.constellation.u0_rad;
    cc->mask_rad = sc.elev_mask_rad;
    c->mcfg.sigma_pr_ft = sc.sigma_pr_ft;
    c->mcfg.sigma_rr_fps = sc.sigma_prr_fps;
    c->meas_dt = sc.meas_interval_s;
    c->resel_dt = sc.reselect_interval_s;
    for (j = 0; j < sc.n_jam; ++j) {
        jam_s[j] = sc.jam[j].start_s;
        jam_e[j] = sc.jam[j].end_s;
    }
    c->n_jam = sc.n_jam;
    return 0;
}

/* The synthetic path (malloc'd, *n samples) and its configuration, or NULL. */
static sim_traj_sample *config_synthetic(run_cfg *c, constellation_cfg *cc, double x0[TS_COUNT],
                                         double jam_s[SIM_MAX_JAM], double jam_e[SIM_MAX_JAM],
                                         size_t *n)
{
    static sim_source dsrc[TS_COUNT];
    sim_traj_sample *traj;
    *n = 15001;
    traj = (sim_traj_sample *)malloc(*n * sizeof *traj);
    if (traj == NULL) {
        return NULL;
    }
    synthetic_path(traj, *n, 0.1);
    truth_default_sources(dsrc);
    c->src = dsrc;
    if (truth_init(&tm, dsrc, &c->p, &traj[0], 1U) != TRUTH_OK) {
        return NULL;
    }
    memcpy(x0, truth_state(&tm), sizeof(double) * TS_COUNT);
    c->p.derive_nav_x0 = 0;
    cc->epoch_s = 14400.0;
    jam_s[0] = 685.0;
    jam_e[0] = 1110.0;
    c->n_jam = 1;
    return traj;
}

static void print_figures(const sim_figures *f)
{
    (void)printf("bench_sim (%s build, %d runs, trajectory: %s, %zu samples, %.0f s)\n", PREC,
                 f->runs, f->traj_kind, f->n, f->sim_s);
    (void)printf("  %-40s %10s %10s %10s %14s\n", "", "median ms", "min ms", "cpu ms",
                 "sim s / wall s");
    (void)printf("  %-40s %10.3f %10.3f %10.3f %14.0f\n", "truth propagation (54 states, noise)",
                 f->tr_med, f->tr_min, f->tr_cpu, f->sim_s / (f->tr_med * 1e-3));
    (void)printf("  %-40s %10.3f %10.3f %10.3f %14.0f\n", "truth + selection + measurements",
                 f->all_med, f->all_min, f->all_cpu, f->sim_s / (f->all_med * 1e-3));
    (void)printf("  measurements generated: %ld; per step %.1f ns (truth)\n", f->nm,
                 f->tr_med * 1e6 / (double)(f->n - 1));
    if (f->np_ms > 0.0) {
        (void)printf("  numpy reference (same scheme): %.4f ms/step -> %.0f ms per mission; "
                     "C truth is %.0fx faster per step\n", f->np_ms, f->np_ms * (double)(f->n - 1),
                     f->np_ms * (double)(f->n - 1) / f->tr_med);
    } else {
        (void)printf("  numpy reference: not run\n");
    }
}

/* The figures as JSON to out_path; 0 or 1. */
static int write_figures(const char *out_path, const sim_figures *f)
{
    FILE *fp = fopen(out_path, "w");
    if (fp == NULL) {
        (void)fprintf(stderr, "bench_sim: cannot write %s\n", out_path);
        return 1;
    }
    (void)fprintf(fp, "{\n");
    (void)fprintf(fp, "  \"sim_trajectory_%s\": \"%s\",\n", PREC, f->traj_kind);
    (void)fprintf(fp, "  \"sim_runs_%s\": %d,\n", PREC, f->runs);
    (void)fprintf(fp, "  \"sim_samples_%s\": %zu,\n", PREC, f->n);
    (void)fprintf(fp, "  \"sim_mission_s_%s\": %.6g,\n", PREC, f->sim_s);
    (void)fprintf(fp, "  \"sim_measurements_%s\": %ld,\n", PREC, f->nm);
    (void)fprintf(fp, "  \"sim_truth_ms_%s\": %.6g,\n", PREC, f->tr_med);
    (void)fprintf(fp, "  \"sim_truth_min_ms_%s\": %.6g,\n", PREC, f->tr_min);
    (void)fprintf(fp, "  \"sim_truth_cpu_ms_%s\": %.6g,\n", PREC, f->tr_cpu);
    (void)fprintf(fp, "  \"sim_truth_sim_s_per_wall_s_%s\": %.6g,\n", PREC,
                  f->sim_s / (f->tr_med * 1e-3));
    (void)fprintf(fp, "  \"sim_truth_meas_ms_%s\": %.6g,\n", PREC, f->all_med);
    (void)fprintf(fp, "  \"sim_truth_meas_min_ms_%s\": %.6g,\n", PREC, f->all_min);
    (void)fprintf(fp, "  \"sim_truth_meas_cpu_ms_%s\": %.6g,\n", PREC, f->all_cpu);
    (void)fprintf(fp, "  \"sim_truth_meas_sim_s_per_wall_s_%s\": %.6g,\n", PREC,
                  f->sim_s / (f->all_med * 1e-3));
    (void)fprintf(fp, "  \"sim_numpy_ms_per_step_%s\": %.6g,\n", PREC, f->np_ms);
    (void)fprintf(fp, "  \"sim_numpy_mission_ms_%s\": %.6g,\n", PREC,
                  f->np_ms > 0.0 ? f->np_ms * (double)(f->n - 1) : -1.0);
    (void)fprintf(fp, "  \"sim_speedup_truth_vs_numpy_%s\": %.6g\n", PREC,
                  f->np_ms > 0.0 ? f->np_ms * (double)(f->n - 1) / f->tr_med : -1.0);
    (void)fprintf(fp, "}\n");
    return fclose(fp) == 0 ? 0 : 1;
}

int main(int argc, char **argv)
{
    static double x0[TS_COUNT], jam_s[SIM_MAX_JAM], jam_e[SIM_MAX_JAM];
    const char *out_path = NULL;
    const char *scenario = IGI_SOURCE_DIR "/tools/scenarios/f4_mission.yaml";
    sim_traj_sample *traj;
    sim_figures f;
    run_cfg c;
    constellation_cfg cc;
    int use_numpy = 1, rc;
    long nm0 = 0;

    memset(&f, 0, sizeof f);
    f.runs = DEFAULT_RUNS;
    f.traj_kind = "scenario";
    f.np_ms = -1.0;
    rc = parse_args(argc, argv, &out_path, &f.runs, &scenario, &use_numpy);
    if (rc != 0) {
        return rc;
    }
    memset(&c, 0, sizeof c);
    truth_default_params(&c.p);
    constellation_default_cfg(&cc);
    meas_default_cfg(&c.mcfg);
    c.meas_dt = 5.0;
    c.resel_dt = 300.0;
    traj = scenario_traj(scenario, &f.n);
    if (traj != NULL) {
        if (config_from_scenario(&c, &cc, x0, jam_s, jam_e) != 0) {
            return 1;
        }
    } else {
        f.traj_kind = "synthetic straight-and-turns (scenario unavailable)";
        traj = config_synthetic(&c, &cc, x0, jam_s, jam_e, &f.n);
        if (traj == NULL) {
            return 1;
        }
    }
    c.traj = traj;
    c.n = f.n;
    c.x0 = x0;
    c.jam_s = jam_s;
    c.jam_e = jam_e;
    if (constellation_init(&c.cons, &cc) != 0) {
        return 1;
    }
    (void)one_run(&c, 1, 1U, &f.sim_s);                /* warm-up */
    if (time_it(&c, 0, f.runs, &f.tr_med, &f.tr_min, &f.tr_cpu, &nm0) != 0 ||
        time_it(&c, 1, f.runs, &f.all_med, &f.all_min, &f.all_cpu, &f.nm) != 0) {
        (void)fprintf(stderr, "bench_sim: a run failed\n");
        return 1;
    }
    f.sim_s = traj[f.n - 1].t_s - traj[0].t_s;
    if (use_numpy) {
        f.np_ms = numpy_ms_per_step();
    }
    print_figures(&f);
    rc = write_figures(out_path, &f);
    free(traj);
    return rc;
}
