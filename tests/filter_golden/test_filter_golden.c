/*
 * test_filter_golden.c -- the firmware filter (U-D, Thornton/Bierman, scaled
 * states; firmware/include/igi/filter.h) replayed on two filter input
 * streams, against the independent numpy reference (conventional covariance
 * form, Joseph updates, float64; tools/igi/reference/filter_ref.py) for designs
 * A, B, C and both measurement linearizations.  Golden files, written by
 * tools/igi/reference/gen_filter_golden.py (format in its docstring):
 *   tests/golden/filter_<D>_<lin>.txt from the synthetic stream
 *     tests/golden/filter_stream_synth.txt (40 cycles, full detail, below);
 *   tests/golden/filter_mission_<D>_<lin>.txt from the F-4 mission stream
 *     tests/golden/filter_stream_mission.txt (`igi-sim --dump-inputs`, the
 *     default scenario, 0-690 s: cruise, the figure eight and descent to
 *     10,000 ft, the 60/70-deg-bank zig-zags, the 5-g pull-up and climb, the
 *     start of jamming at 685 s): every one of the 138 cycles, states and
 *     sigmas before and after the update (the 1088 measurements are
 *     processed, not compared one by one: the synthetic files do that).
 *     Both linearizations fit in the size budget (1.8 MB stream + 6 x
 *     0.2 MB).  Tolerances (TOL_MISSION_*): double, the general 1e-9
 *     (measured |dx|/sigma <= 4.0e-12, |dsigma|/sigma <= 2.1e-12 over the 6
 *     runs, as on the synthetic stream: the maneuvers do not worsen the
 *     conditioning); float 5e-3 and 2e-4 (measured <= 1.8e-3 and 4.6e-5: the
 *     float input rounding below, over 3.5x more cycles; ~3x margin).
 *
 * Compared, for the first GOLDEN_CYCLES 5-s cycles (the stream's 40: level
 * flight, a 45-deg-bank turn, a descent, then 8 cycles of jamming):
 *   - each state estimate and 1-sigma after the time update and after the
 *     cycle's 8 scalar updates, as |C - numpy| / sigma_numpy of that state;
 *   - the diagonal process noise of every cycle (CIRIS Eqs. 3-1, 3-2, 3-7,
 *     clock, gyro, altimeter Eqs. 3-11, 3-13, 3-16, 3-27), relatively;
 *   - each scalar measurement's predicted value z_hat and residual in units
 *     of sqrt(innovation variance), and the innovation variance relatively;
 *   - the measurement gradients (some cycles), element i scaled by sigma_i
 *     and divided by sqrt(innovation variance): the change of z_hat that a
 *     gradient error makes for a 1-sigma state error, in innovation sigmas.
 *
 * Tolerances (why): the two sides are different algorithms on the same
 * model -- U-D factors in scaled units against a full P, Thornton against
 * Phi P Phi^T + Q, Bierman against Joseph -- so they agree to rounding error
 * amplified by the conditioning of the problem, not bit for bit.
 *   double: rounding is eps = 2.2e-16 per operation; the update of a state
 *     whose sigma falls by 1e2..1e3 (position 6000 ft -> 7 ft, clock phase
 *     1000 ft -> 10 ft), over 320 scalar updates and 2000 INS steps, loses a
 *     few decades: measured |dx|/sigma ~2e-12.  Tolerance 1e-9 sigma for
 *     estimates, sigmas, z_hat and residual (in innovation sigmas) and the
 *     innovation variance (relative); closed-form quantities (Q, gradients)
 *     1e-12, which is ~1e4 eps.  best_estimate the same (TOL_BEST_* below).
 *   float: eps = 1.2e-7, and the inputs themselves are rounded to float
 *     before the filter sees them: latitude and longitude to ~6e-8 rad
 *     (~1 ft on the ground), satellite ECEF coordinates (~8e7 ft) to ~4 ft,
 *     the altitude (~2.4e4 ft) to ~2e-3 ft, so that the line of sight
 *     carries ~1e-7 relative errors applied to ~7000-ft INS position errors,
 *     and the altitude change of a level cycle (Eq. 3-16, 3-27) carries
 *     ~1e-4 relative error.  Measured: |dx|/sigma ~1e-3, |dsigma|/sigma
 *     ~1.5e-5, Q ~3e-5, z_hat ~3e-4, innovation variance ~3e-6, gradient
 *     ~7e-7.  Tolerances, about 5x above: 5e-3, 1e-4, 2e-4, 2e-3, 2e-5, 5e-6.
 * The measured figures are printed by every test (the report quotes them).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "igi/filter.h"
#include "igi_stream/convert.h"
#include "igi_stream/reader.h"
#include "unity.h"

#define STREAM_PATH IGI_SOURCE_DIR "/tests/golden/filter_stream_synth.txt"
#define MISSION_STREAM_PATH IGI_SOURCE_DIR "/tests/golden/filter_stream_mission.txt"
#define GOLDEN_DIR IGI_SOURCE_DIR "/tests/golden/"
#define GOLDEN_CYCLES 40
#define MISSION_CYCLES 138        /* 5 .. 690 s: through the start of jamming (685 s) */
#define MAX_CYCLES 160
#define MISSION_MEAS (136 * 8)    /* 4 pr + 4 prr per cycle, 5 .. 680 s */
#define MAX_MEAS 16
#define NMAX IGI_FILTER_MAX_STATES
#define LINE_LEN 4096

#if IGI_REAL_IS_FLOAT
#define TOL_STATE_SIGMA 5e-3   /* |dx|/sigma */
#define TOL_SIGMA_REL 1e-4     /* |dsigma|/sigma */
#define TOL_Q_REL 2e-4
#define TOL_MEAS_SIGMA 2e-3    /* z_hat, residual: in sqrt(innovation variance) */
#define TOL_S_REL 2e-5         /* innovation variance, relative */
#define TOL_GRAD 5e-6
#define TOL_BEST_STATE_SIGMA TOL_STATE_SIGMA
#define TOL_BEST_MEAS_SIGMA TOL_MEAS_SIGMA
#define TOL_MISSION_STATE_SIGMA 5e-3  /* measured 1.8e-3 */
#define TOL_MISSION_SIGMA_REL 2e-4    /* measured 4.6e-5 */
#define PRECISION "float"
#else
#define TOL_STATE_SIGMA 1e-9
#define TOL_SIGMA_REL 1e-9
#define TOL_Q_REL 1e-12
#define TOL_MEAS_SIGMA 1e-9
#define TOL_S_REL 1e-9
#define TOL_GRAD 1e-12
/* best_estimate: the same as legacy.  Its range-rate prediction
 * rho_dot(best) - rho_dot(INS) is formed without differencing large numbers
 * (docs/filter.md) and is within 4e-15 ft/s of an 80-bit evaluation on the
 * same state (mission and synthetic streams; pseudo-range 1.6e-11 ft), the
 * numpy reference within 3e-12 ft/s: measured |dx|/sigma 3.8e-12, z_hat
 * 5.6e-12 innovation sigmas.  (A midpoint rule for the rotation of the local
 * axes was off by 5.9e-9 ft/s and needed 1e-7 here.) */
#define TOL_BEST_STATE_SIGMA TOL_STATE_SIGMA
#define TOL_BEST_MEAS_SIGMA TOL_MEAS_SIGMA
#define TOL_MISSION_STATE_SIGMA TOL_STATE_SIGMA  /* measured 4.0e-12 */
#define TOL_MISSION_SIGMA_REL TOL_SIGMA_REL      /* measured 2.1e-12 */
#define PRECISION "double"
#endif

typedef struct golden_meas {
    int is_prr;
    int sat;
    int has_grad;
    double z_hat, residual, innov_var;
    double h[NMAX];
} golden_meas;

typedef struct golden_cycle {
    double t_s;
    double prior_x[NMAX], prior_s[NMAX], post_x[NMAX], post_s[NMAX], q[NMAX];
    int have_prior, have_post, have_q;
    int n_meas, n_grad;
    golden_meas meas[MAX_MEAS];
} golden_cycle;

typedef struct golden_file {
    char design;
    char lin[16];
    size_t n;
    int n_cycles;
    char names[NMAX][16];
    golden_cycle cyc[MAX_CYCLES + 1]; /* 1-based */
} golden_file;

/* The worst agreement seen in one replay. */
typedef struct agreement {
    double state, sigma, q, z_hat, residual, innov_var, grad;
    int state_cycle, sigma_cycle;
    size_t state_idx, sigma_idx, q_idx;
    int q_cycle;
    int cycles_compared, meas_compared, grads_compared;
    char where[256];           /* first hard failure (status or count), or "" */
} agreement;

static golden_file gf;
static igi_filter filt;
static igi_filter_scratch filt_scratch;
static agreement ag;

void setUp(void)
{
    memset(&ag, 0, sizeof ag);
}
void tearDown(void) {}

/* ---- golden file ----------------------------------------------------- */

/* Next blank-separated token of *p (modified in place), or NULL. */
static char *next_token(char **p)
{
    char *s = *p, *tok;
    while (*s == ' ' || *s == '\t' || *s == '\r' || *s == '\n') {
        s++;
    }
    if (*s == '\0') {
        *p = s;
        return NULL;
    }
    tok = s;
    while (*s != '\0' && *s != ' ' && *s != '\t' && *s != '\r' && *s != '\n') {
        s++;
    }
    if (*s != '\0') {
        *s++ = '\0';
    }
    *p = s;
    return tok;
}

static int token_double(char **p, double *out)
{
    char *tok = next_token(p);
    char *end = NULL;
    if (tok == NULL) {
        return -1;
    }
    *out = strtod(tok, &end);
    return (end == tok || *end != '\0') ? -1 : 0;
}

static int token_int(char **p, int *out)
{
    double v;
    if (token_double(p, &v) != 0 || v < 0.0 || v > 1e6) {
        return -1;
    }
    *out = (int)v;
    return 0;
}

static int token_doubles(char **p, double *out, size_t count)
{
    size_t i;
    for (i = 0; i < count; i++) {
        if (token_double(p, &out[i]) != 0) {
            return -1;
        }
    }
    return 0;
}

/* Load tests/golden/filter_<design>_<lin>.txt into gf; message on failure. */
static void load_golden(const char *prefix, char design, const char *lin, int want_cycles)
{
    char path[512], line[LINE_LEN], msg[640];
    FILE *fp;
    long lineno = 0;
    memset(&gf, 0, sizeof gf);
    (void)snprintf(path, sizeof path, GOLDEN_DIR "filter_%s%c_%s.txt", prefix, design, lin);
    fp = fopen(path, "r");
    if (fp == NULL) {
        (void)snprintf(msg, sizeof msg, "cannot open %s", path);
        TEST_FAIL_MESSAGE(msg);
    }
    while (fgets(line, sizeof line, fp) != NULL) {
        char *p = line;
        char *key;
        int cyc = 0, bad = 0;
        golden_cycle *gc = NULL;
        lineno++;
        if (strchr(line, '\n') == NULL && !feof(fp)) {
            bad = 1;                                     /* line too long */
        }
        key = bad ? NULL : next_token(&p);
        if (key == NULL || key[0] == '#') {
            if (!bad) {
                continue;
            }
        } else if (strcmp(key, "golden") == 0) {
            /* golden 1 <design> <linearization> <n_states> <n_cycles> */
            char *ver = next_token(&p), *d = next_token(&p), *l = next_token(&p);
            int n = 0;
            bad = (ver == NULL || d == NULL || l == NULL || strcmp(ver, "1") != 0 ||
                   d[0] != design || strcmp(l, lin) != 0 || token_int(&p, &n) != 0 ||
                   token_int(&p, &gf.n_cycles) != 0 || n < 1 || n > NMAX ||
                   gf.n_cycles > MAX_CYCLES);
            if (!bad) {
                gf.n = (size_t)n;
            }
        } else if (strcmp(key, "states") == 0) {
            size_t i;
            for (i = 0; i < gf.n && !bad; i++) {
                char *nm = next_token(&p);
                if (nm == NULL) {
                    bad = 1;
                } else {
                    (void)snprintf(gf.names[i], sizeof gf.names[i], "%s", nm);
                }
            }
        } else if (strcmp(key, "units") == 0) {
            continue;
        } else if (token_int(&p, &cyc) != 0 || cyc < 1 || cyc > gf.n_cycles) {
            bad = 1;
        } else {
            gc = &gf.cyc[cyc];
            if (strcmp(key, "prior") == 0 || strcmp(key, "post") == 0) {
                int post = (key[1] == 'o');
                bad = token_double(&p, &gc->t_s) != 0 ||
                      token_doubles(&p, post ? gc->post_x : gc->prior_x, gf.n) != 0 ||
                      token_doubles(&p, post ? gc->post_s : gc->prior_s, gf.n) != 0;
                if (post) {
                    gc->have_post = 1;
                } else {
                    gc->have_prior = 1;
                }
            } else if (strcmp(key, "q") == 0) {
                bad = token_doubles(&p, gc->q, gf.n) != 0;
                gc->have_q = 1;
            } else if (strcmp(key, "grad") == 0 || strcmp(key, "meas") == 0) {
                char *kind = next_token(&p);
                int sat = 0;
                golden_meas *gm;
                int is_grad = (key[0] == 'g');
                int idx = gc->n_meas;      /* a grad line precedes its meas line */
                bad = (kind == NULL || token_int(&p, &sat) != 0 || idx >= MAX_MEAS);
                if (!bad) {
                    gm = &gc->meas[idx];
                    gm->is_prr = (strcmp(kind, "prr") == 0);
                    gm->sat = sat;
                    if (is_grad) {
                        gm->has_grad = 1;
                        gc->n_grad++;
                        bad = token_doubles(&p, gm->h, gf.n) != 0;
                    } else {
                        bad = token_double(&p, &gm->z_hat) != 0 ||
                              token_double(&p, &gm->residual) != 0 ||
                              token_double(&p, &gm->innov_var) != 0;
                        gc->n_meas++;
                    }
                }
            } else {
                bad = 1;
            }
        }
        if (bad) {
            (void)fclose(fp);
            (void)snprintf(msg, sizeof msg, "%s:%ld: malformed golden line", path, lineno);
            TEST_FAIL_MESSAGE(msg);
        }
    }
    (void)fclose(fp);
    gf.design = design;
    (void)snprintf(gf.lin, sizeof gf.lin, "%s", lin);
    if (gf.n == 0 || gf.n_cycles < want_cycles) {
        (void)snprintf(msg, sizeof msg, "%s: no header or fewer than %d cycles", path,
                       want_cycles);
        TEST_FAIL_MESSAGE(msg);
    }
}

/* ---- comparison -------------------------------------------------------- */

static double dabs(double v) { return v < 0.0 ? -v : v; }

static void note_fail(const char *what, int cycle, int status)
{
    if (ag.where[0] == '\0') {
        (void)snprintf(ag.where, sizeof ag.where, "%s failed at cycle %d (status %d %s)",
                       what, cycle, status, igi_status_name((igi_status)status));
    }
}

static void compare_state(int cycle, const double *gx, const double *gs)
{
    igi_filter_estimate est;
    size_t i;
    igi_status st = igi_filter_get_estimate(&filt, &est);
    if (st != IGI_OK) {
        note_fail("igi_filter_get_estimate", cycle, (int)st);
        return;
    }
    if (est.n_states != gf.n) {
        note_fail("state count", cycle, -100);
        return;
    }
    for (i = 0; i < gf.n; i++) {
        double dx = dabs((double)est.x[i] - gx[i]) / gs[i];
        double ds = dabs((double)est.sigma[i] - gs[i]) / gs[i];
        if (!(dx <= ag.state)) {            /* NaN counts as the worst */
            ag.state = (dx == dx) ? dx : 1e300;
            ag.state_cycle = cycle;
            ag.state_idx = i;
        }
        if (!(ds <= ag.sigma)) {
            ag.sigma = (ds == ds) ? ds : 1e300;
            ag.sigma_cycle = cycle;
            ag.sigma_idx = i;
        }
    }
}

static void compare_q(int cycle)
{
    igi_filter_raw raw;
    size_t i;
    igi_status st = igi_filter_get_raw(&filt, &raw);
    if (st != IGI_OK) {
        note_fail("igi_filter_get_raw", cycle, (int)st);
        return;
    }
    for (i = 0; i < gf.n; i++) {
        double sc = (double)raw.scale[i];
        double q = (double)raw.q_last[i] / (sc * sc);     /* internal -> report units */
        double g = gf.cyc[cycle].q[i];
        double d = (g != 0.0) ? dabs(q - g) / dabs(g) : dabs(q);
        if (!(d <= ag.q)) {
            ag.q = (d == d) ? d : 1e300;
            ag.q_idx = i;
            ag.q_cycle = cycle;
        }
    }
}

static void worst(double *slot, double v)
{
    if (!(v <= *slot)) {
        *slot = (v == v) ? v : 1e300;
    }
}

/* Replay a stream through the C filter for one design/linearization over
 * n_cycles cycles; states_only: the golden file has states and sigmas only
 * (mission), so Q and the measurements are processed but not compared. */
static void replay(igi_design design, igi_linearization lin, const char *stream_path,
                   int n_cycles, int states_only)
{
    stream_reader rd;
    stream_record rec;
    igi_filter_config cfg;
    int cycle = 0, meas_idx = 0, res;
    igi_status st;

    st = igi_filter_default_config(&cfg);

    cfg.design = design;
    TEST_ASSERT_EQUAL_INT_MESSAGE(IGI_OK, st, "igi_filter_default_config");
    cfg.linearization = lin;
    cfg.gate_sigma = IGI_R(0.0);          /* the reference has no gate */

    TEST_ASSERT_EQUAL_INT_MESSAGE(0, stream_reader_open_file(&rd, stream_path), rd.msg);
    while ((res = stream_reader_next(&rd, &rec)) == STREAM_RECORD && ag.where[0] == '\0') {
        if (rec.kind == STREAM_REC_INIT) {
            igi_nav_state nav0;
            (void)stream_record_to_nav_state(&rec, &nav0);
            st = igi_filter_init(&filt, &cfg, &nav0, &filt_scratch);
            if (st != IGI_OK) {
                note_fail("igi_filter_init", 0, (int)st);
            }
        } else if (rec.kind == STREAM_REC_INS) {
            igi_ins_sample s;
            (void)stream_record_to_ins_sample(&rec, &s);
            st = igi_filter_ins_sample(&filt, &s);
            if (st != IGI_OK) {
                note_fail("igi_filter_ins_sample", cycle, (int)st);
            }
        } else if (rec.kind == STREAM_REC_TU) {
            if (cycle >= 1) {
                if (!states_only && meas_idx != gf.cyc[cycle].n_meas) {
                    note_fail("measurement count of a cycle", cycle, -101);
                }
                compare_state(cycle, gf.cyc[cycle].post_x, gf.cyc[cycle].post_s);
                ag.cycles_compared++;
            }
            if (cycle >= n_cycles) {
                break;
            }
            st = igi_filter_time_update(&filt);
            if (st != IGI_OK) {
                note_fail("igi_filter_time_update", cycle + 1, (int)st);
                break;
            }
            cycle++;
            meas_idx = 0;
            compare_state(cycle, gf.cyc[cycle].prior_x, gf.cyc[cycle].prior_s);
            if (!states_only) {
                compare_q(cycle);
            }
        } else if ((rec.kind == STREAM_REC_PR || rec.kind == STREAM_REC_PRR) && cycle >= 1) {
            const golden_meas *gm = &gf.cyc[cycle].meas[meas_idx < MAX_MEAS ? meas_idx : 0];
            int is_prr = (rec.kind == STREAM_REC_PRR);
            stream_meas zm;
            igi_real h[NMAX], z_hat;
            igi_meas_result mr;
            double sq;
            (void)stream_record_to_meas(&rec, &zm);
            if (states_only) {
                st = stream_meas_apply(&filt, &zm, &mr);
                if (st != IGI_OK || !mr.accepted) {
                    note_fail(is_prr ? "igi_filter_range_rate" : "igi_filter_pseudorange",
                              cycle, st != IGI_OK ? (int)st : -103);
                    break;
                }
                ag.meas_compared++;
                continue;
            }
            if (meas_idx >= gf.cyc[cycle].n_meas || gm->is_prr != is_prr ||
                gm->sat != rec.sat_id) {
                note_fail("measurement order against the golden file", cycle, -102);
                break;
            }
            sq = sqrt(gm->innov_var);
            if (gm->has_grad) {
                size_t i;
                st = is_prr ? igi_filter_predict_prr(&filt, zm.sat_ecef_ft, zm.sat_vel_ecef_fps,
                                                     h, &z_hat)
                            : igi_filter_predict_pr(&filt, zm.sat_ecef_ft, h, &z_hat);
                if (st != IGI_OK) {
                    note_fail("igi_filter_predict_pr/prr", cycle, (int)st);
                    break;
                }
                for (i = 0; i < gf.n; i++) {
                    /* z change per 1-sigma state error, in innovation sigmas */
                    double sig = gf.cyc[cycle].prior_s[i];
                    worst(&ag.grad, dabs((double)h[i] - gm->h[i]) * sig / sq);
                }
                ag.grads_compared++;
            }
            st = stream_meas_apply(&filt, &zm, &mr);
            if (st != IGI_OK || !mr.accepted) {
                note_fail(is_prr ? "igi_filter_range_rate" : "igi_filter_pseudorange", cycle,
                          st != IGI_OK ? (int)st : -103);
                break;
            }
            worst(&ag.z_hat, dabs((double)mr.predicted - gm->z_hat) / sq);
            worst(&ag.residual, dabs((double)mr.residual - gm->residual) / sq);
            worst(&ag.innov_var, dabs((double)mr.innov_var - gm->innov_var) / gm->innov_var);
            ag.meas_compared++;
            meas_idx++;
        }
    }
    if (res == STREAM_ERROR) {
        (void)snprintf(ag.where, sizeof ag.where, "stream: %s", rd.msg);
    }
    /* The stream may end right after the last compared cycle. */
    if (res == STREAM_END && cycle == n_cycles && ag.cycles_compared == n_cycles - 1) {
        compare_state(cycle, gf.cyc[cycle].post_x, gf.cyc[cycle].post_s);
        ag.cycles_compared++;
    }
    stream_reader_close(&rd);
}

static void check_design(igi_design design, char dch, igi_linearization lin, const char *lname)
{
    char msg[512];
    int expect_meas = 0, expect_grads = 0, k;
    load_golden("", dch, lname, GOLDEN_CYCLES);
    for (k = 1; k <= GOLDEN_CYCLES; k++) {
        expect_meas += gf.cyc[k].n_meas;
        expect_grads += gf.cyc[k].n_grad;
        TEST_ASSERT_TRUE_MESSAGE(gf.cyc[k].have_prior && gf.cyc[k].have_post &&
                                 gf.cyc[k].have_q, "golden cycle incomplete");
    }
    replay(design, lin, STREAM_PATH, GOLDEN_CYCLES, 0);
    (void)snprintf(msg, sizeof msg,
                   "%c %s %s: max |dx|/sigma %.3g (cycle %d %s), max |dsigma|/sigma %.3g "
                   "(cycle %d %s), Q rel %.3g (cycle %d %s), z_hat %.3g, residual %.3g, innov var rel "
                   "%.3g, gradient %.3g [%d cycles, %d meas, %d gradients]",
                   dch, lname, PRECISION, ag.state, ag.state_cycle, gf.names[ag.state_idx],
                   ag.sigma, ag.sigma_cycle, gf.names[ag.sigma_idx], ag.q, ag.q_cycle,
                   gf.names[ag.q_idx], ag.z_hat,
                   ag.residual, ag.innov_var, ag.grad, ag.cycles_compared,
                   ag.meas_compared, ag.grads_compared);
    printf("%s\n", msg);
    TEST_ASSERT_EQUAL_STRING_MESSAGE("", ag.where, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(GOLDEN_CYCLES, ag.cycles_compared, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(expect_meas, ag.meas_compared, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(expect_grads, ag.grads_compared, msg);
    TEST_ASSERT_TRUE_MESSAGE(expect_meas > 0 && expect_grads > 0, "golden file has no measurements");
    TEST_ASSERT_TRUE_MESSAGE(ag.state <= (lin == IGI_LIN_BEST_ESTIMATE ? TOL_BEST_STATE_SIGMA
                                                                      : TOL_STATE_SIGMA), msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.sigma <= TOL_SIGMA_REL, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.q <= TOL_Q_REL, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.z_hat <= (lin == IGI_LIN_BEST_ESTIMATE ? TOL_BEST_MEAS_SIGMA
                                                                      : TOL_MEAS_SIGMA), msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.residual <= (lin == IGI_LIN_BEST_ESTIMATE ? TOL_BEST_MEAS_SIGMA
                                                                         : TOL_MEAS_SIGMA), msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.innov_var <= TOL_S_REL, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.grad <= TOL_GRAD, msg);
}

/* The F-4 mission stream: every cycle's states and sigmas, before and after
 * the measurement update (tolerances TOL_MISSION_*, header comment). */
static void check_mission(igi_design design, char dch, igi_linearization lin,
                          const char *lname)
{
    char msg[512];
    int k;
    load_golden("mission_", dch, lname, MISSION_CYCLES);
    for (k = 1; k <= MISSION_CYCLES; k++) {
        TEST_ASSERT_TRUE_MESSAGE(gf.cyc[k].have_prior && gf.cyc[k].have_post,
                                 "mission golden cycle incomplete");
    }
    replay(design, lin, MISSION_STREAM_PATH, MISSION_CYCLES, 1);
    (void)snprintf(msg, sizeof msg,
                   "mission %c %s %s: max |dx|/sigma %.3g (cycle %d %s), max |dsigma|/sigma "
                   "%.3g (cycle %d %s) [%d cycles, %d meas]",
                   dch, lname, PRECISION, ag.state, ag.state_cycle, gf.names[ag.state_idx],
                   ag.sigma, ag.sigma_cycle, gf.names[ag.sigma_idx], ag.cycles_compared,
                   ag.meas_compared);
    printf("%s\n", msg);
    TEST_ASSERT_EQUAL_STRING_MESSAGE("", ag.where, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(MISSION_CYCLES, ag.cycles_compared, msg);
    TEST_ASSERT_EQUAL_INT_MESSAGE(MISSION_MEAS, ag.meas_compared, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.state <= TOL_MISSION_STATE_SIGMA, msg);
    TEST_ASSERT_TRUE_MESSAGE(ag.sigma <= TOL_MISSION_SIGMA_REL, msg);
}

static void test_mission_a_legacy_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_A, 'A', IGI_LIN_LEGACY, "legacy");
}
static void test_mission_a_best_estimate_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_A, 'A', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}
static void test_mission_b_legacy_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_B, 'B', IGI_LIN_LEGACY, "legacy");
}
static void test_mission_b_best_estimate_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_B, 'B', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}
static void test_mission_c_legacy_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_C, 'C', IGI_LIN_LEGACY, "legacy");
}
static void test_mission_c_best_estimate_matches_numpy_reference(void)
{
    check_mission(IGI_DESIGN_C, 'C', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}

static void test_design_a_legacy_matches_numpy_reference(void)
{
    check_design(IGI_DESIGN_A, 'A', IGI_LIN_LEGACY, "legacy");
}
static void test_design_a_best_estimate_matches_numpy_reference(void)
{
    check_design(IGI_DESIGN_A, 'A', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}
static void test_design_b_legacy_matches_numpy_reference(void)
{
    check_design(IGI_DESIGN_B, 'B', IGI_LIN_LEGACY, "legacy");
}
static void test_design_b_best_estimate_matches_numpy_reference(void)
{
    check_design(IGI_DESIGN_B, 'B', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}
static void test_design_c_legacy_matches_numpy_reference(void)
{
    check_design(IGI_DESIGN_C, 'C', IGI_LIN_LEGACY, "legacy");
}
static void test_design_c_best_estimate_matches_numpy_reference(void)
{
    check_design(IGI_DESIGN_C, 'C', IGI_LIN_BEST_ESTIMATE, "best_estimate");
}

int main(void)
{
    UNITY_BEGIN();
    RUN_TEST(test_design_a_legacy_matches_numpy_reference);
    RUN_TEST(test_design_a_best_estimate_matches_numpy_reference);
    RUN_TEST(test_design_b_legacy_matches_numpy_reference);
    RUN_TEST(test_design_b_best_estimate_matches_numpy_reference);
    RUN_TEST(test_design_c_legacy_matches_numpy_reference);
    RUN_TEST(test_design_c_best_estimate_matches_numpy_reference);
    RUN_TEST(test_mission_a_legacy_matches_numpy_reference);
    RUN_TEST(test_mission_a_best_estimate_matches_numpy_reference);
    RUN_TEST(test_mission_b_legacy_matches_numpy_reference);
    RUN_TEST(test_mission_b_best_estimate_matches_numpy_reference);
    RUN_TEST(test_mission_c_legacy_matches_numpy_reference);
    RUN_TEST(test_mission_c_best_estimate_matches_numpy_reference);
    return UNITY_END();
}
